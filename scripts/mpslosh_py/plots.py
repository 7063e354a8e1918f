"""The figures of the scripts (matplotlib, Agg: files only, no display)."""
import numpy as np


def pyplot():
    """matplotlib.pyplot on the Agg backend."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    return plt


def time_histories(curves, title, png):
    """One panel per curve (name, y label, t, y, reference): the run's signal over time, with the
    reference (t, y, label), or a list of them, behind it where there is one (validate.py)."""
    plt = pyplot()
    fig, axes = plt.subplots(len(curves), 1, figsize=(10, 3.2 * len(curves)), dpi=110, squeeze=False)
    for ax, (name, label, t, y, reference) in zip(axes[:, 0], curves):
        references = reference if isinstance(reference, list) else [reference] if reference is not None else []
        for (rt, ry, rlabel), colour in zip(references, ["black", "tab:gray", "tab:green"]):
            ax.plot(rt, ry, lw=0.8, color=colour, alpha=0.7, ls="-" if colour == "black" else "--", label=rlabel)
        ax.plot(t, y, lw=0.8, color="tab:blue", label=f"mpslosh {name}")
        ax.set_xlabel("time (s)")
        ax.set_ylabel(label)
        ax.set_xlim(0, t[-1])
        ax.grid(alpha=0.3)
        ax.legend(loc="upper left", fontsize=8)
    axes[0, 0].set_title(title)
    fig.tight_layout()
    fig.savefig(png)
    plt.close(fig)


def probe_history(t, p, probe, maxima, title, png):
    """A probe's pressure over time, with its period maxima (window start, time, value) marked
    when given (plot_probes.py)."""
    plt = pyplot()
    fig, ax = plt.subplots(figsize=(9, 3.6), dpi=110)
    ax.plot(t, p, lw=0.8, color="tab:blue", label=f"probe {probe}")
    if maxima is not None:
        ax.plot([m[1] for m in maxima], [m[2] for m in maxima], "v", color="tab:red", ms=5, label="period peak")
    ax.set_xlabel("time (s)")
    ax.set_ylabel("pressure (Pa)")
    ax.set_title(title)
    ax.grid(alpha=0.3)
    ax.legend(loc="upper right", fontsize=8)
    fig.tight_layout()
    fig.savefig(png)
    plt.close(fig)


def stacked_runs(panels, title, png):
    """One panel per run (t, p, heading) on one time and pressure axis (plot_runs.py)."""
    plt = pyplot()
    fig, axes = plt.subplots(len(panels), 1, figsize=(10, 1.9 * len(panels)), sharex=True, sharey=True)
    for ax, (t, p, heading) in zip(np.atleast_1d(axes), panels):
        ax.plot(t, p, lw=0.7)
        ax.set_title(heading, fontsize=9, loc="left")
        ax.set_ylabel("P (Pa)")
        ax.grid(alpha=0.3)
    np.atleast_1d(axes)[-1].set_xlabel("time (s)")
    if title:
        fig.suptitle(title)
    fig.tight_layout()
    fig.savefig(png, dpi=110)
    plt.close(fig)


def overlaid_runs(series, reference, ylabel, title, png):
    """Several runs' (t, y, label) in one panel over a reference (t, y, label) or None (plot_runs.py
    --overlay)."""
    plt = pyplot()
    fig, ax = plt.subplots(figsize=(10, 3.6), dpi=110)
    if reference is not None:
        ax.plot(reference[0], reference[1], lw=1.6, color="black", alpha=0.6, label=reference[2])
    for t, y, label in series:
        ax.plot(t, y, lw=0.8, label=label)
    ax.set_xlabel("time (s)")
    ax.set_ylabel(ylabel)
    ax.set_xlim(0, max(t[-1] for t, _, _ in series))
    ax.grid(alpha=0.3)
    ax.legend(loc="upper left", fontsize=8)
    if title:
        ax.set_title(title)
    fig.tight_layout()
    fig.savefig(png)
    plt.close(fig)


def response_curve(omega_ratio, mean_peak, largest_peak, probe, title, png):
    """Mean and largest period peak against omega / omega_1 (sweep.py collect)."""
    plt = pyplot()
    fig, ax = plt.subplots(figsize=(6, 4))
    ax.plot(omega_ratio, mean_peak, "o-", label="mean peak per period")
    ax.plot(omega_ratio, largest_peak, "s--", label="largest peak")
    ax.set_xlabel("omega / omega_1")
    ax.set_ylabel(f"pressure at {probe} (Pa)")
    ax.set_title(title)
    ax.grid(True, alpha=0.3)
    ax.legend()
    fig.tight_layout()
    fig.savefig(png, dpi=120)
    plt.close(fig)



def energy_budget(runs, title, png):
    """The energy budget of one or more runs (label, energy.csv columns as arrays): the change of
    E since the start and the terms that add up to it (top), the kinetic energy (bottom)."""
    plt = pyplot()
    fig, (top, bottom) = plt.subplots(2, 1, figsize=(10, 7), dpi=110, sharex=True)
    styles = ["-", "--", ":", "-."]
    terms = ["body_force_J", "pressure_J", "collisions_J", "shifting_J", "wall_clamps_J", "viscosity_J", "pressure_clamp_J"]
    colors = dict(zip(terms, ["tab:green", "tab:red", "tab:orange", "tab:purple", "tab:brown", "tab:pink", "tab:gray"]))
    for k, (label, e) in enumerate(runs):
        ls = styles[k % len(styles)]
        t = e["time"]
        top.plot(t, e["change_J"], ls, color="black", lw=1.2, label=f"{label}: change of E")
        for name in terms:
            if name in e and np.any(np.abs(e[name]) > 1e-9 * np.max(np.abs(e["total_J"]))):
                top.plot(t, e[name], ls, color=colors[name], lw=0.9, label=f"{label}: {name[:-2]}")
        bottom.plot(t, e["kinetic_J"], ls, color="tab:blue", lw=0.9, label=f"{label}: kinetic")
    top.set_ylabel("energy since t = 0 (J)")
    bottom.set_ylabel("kinetic energy (J)")
    bottom.set_xlabel("time (s)")
    for ax in (top, bottom):
        ax.grid(alpha=0.3)
        ax.legend(loc="best", fontsize=7, ncol=2)
    top.set_title(title)
    fig.tight_layout()
    fig.savefig(png)
    plt.close(fig)
