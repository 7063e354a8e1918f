"""Signal metrics of probe and gauge histories: t and y are numpy arrays of equal length, t
increasing (seconds)."""
import math

import numpy as np

BIN = 0.005  # s, the averaging bin of the RMS differences and the step of the lag search


# ---------------------------------------------------------------- peaks per period

def trapezoid(y, x):
    """The trapezoidal integral of y over x: NumPy 2's np.trapezoid, or np.trapz before it (removed in 2.0)."""
    integrate = getattr(np, "trapezoid", None) or np.trapz
    return float(integrate(y, x))


def period_maxima(t, y, period, start=0.0):
    """(window start, time, value) of the largest sample of every complete window
    [start + k period, start + (k + 1) period); windows without samples are left out."""
    maxima = []
    while start + period <= t[-1] + 1e-9:
        m = (t >= start) & (t < start + period)
        if m.any():
            k = int(np.argmax(y[m]))
            maxima.append((start, t[m][k], y[m][k]))
        start += period
    return maxima


def period_peaks(t, y, period, start=0.0):
    """period_maxima as {"window_s" (rounded to 0.1 ms), "time_s", "peak"}, for JSON."""
    return [{"window_s": [round(s, 4), round(s + period, 4)], "time_s": float(at), "peak": float(value)}
            for s, at, value in period_maxima(t, y, period, start)]


def peak_summary(t, y, period):
    """period_peaks with their mean, and their mean without the first period (the start-up)."""
    peaks = period_peaks(t, y, period) if period else []
    values = [p["peak"] for p in peaks]
    return {"period_s": period, "peaks": peaks, "mean_of_peaks": float(np.mean(values)) if values else None,
            "mean_of_peaks_after_first": float(np.mean(values[1:])) if len(values) > 1 else None}


def mean_period_peak(t, y, period):
    """Mean of the period peaks after the first period; NaN without any."""
    peaks = [value for _, _, value in period_maxima(t, y, period)[1:]]
    return float(np.mean(peaks)) if peaks else float("nan")


# ---------------------------------------------------------------- running means, envelopes, extrema

def window_samples(t, seconds, minimum):
    """How many samples of the (uniform) time series t span `seconds`, at least `minimum`."""
    return max(minimum, int(round(seconds / (t[1] - t[0]))))


def moving_average(y, samples):
    """Mean over `samples` neighbouring samples, the ends padded with zeros (np.convolve "same")."""
    return np.convolve(y, np.ones(samples) / samples, mode="same")


def running_mean(t, y, width):
    """Centred running mean over width seconds (an odd number of samples, at least 3); NaN in the
    half window at each end."""
    w = window_samples(t, width, 3) | 1
    out = np.full(len(y), np.nan)
    out[w // 2:len(y) - w // 2] = np.convolve(y, np.ones(w) / w, mode="valid")
    return out


def gridded_running_mean(t, y, start, end, width, step=1e-4):
    """y interpolated on a grid of `step` over [start, end) and averaged over `width` seconds
    (moving_average; 0 or one step: as interpolated): (grid, values). For signals sampled at a
    varying dt, such as a Courant-limited run's probes. An even number of samples centres the
    mean half a step early (0.05 ms for 5 ms at the default step)."""
    grid = np.arange(start, end, step)
    values = np.interp(grid, t, y)
    samples = int(round(width / step))
    return grid, (moving_average(values, samples) if samples > 1 else values)


# Before each SPHERIC impact Sensor 1 is dry (the runs read 0 there) over [t - 0.6, t - 0.15] s.
DRY_WINDOW_S = (0.6, 0.15)


def offset_before(t, y, at, window=DRY_WINDOW_S):
    """The mean of y over [at - window[0], at - window[1]]: a sensor's reading while it is dry
    before an event at `at` (SPHERIC's Sensor 1 before an impact), its offset then."""
    m = (t >= at - window[0]) & (t <= at - window[1])
    return float(np.mean(y[m]))


def mean_half_range(t, y, period, smoothing=0.05):
    """Half the peak-to-peak range of each window [k period, (k + 1) period), k >= 1, of the
    moving average over `smoothing` seconds (so that particle noise does not set the extremes),
    averaged over the windows that end `smoothing` before the record; NaN without any."""
    smooth = moving_average(y, window_samples(t, smoothing, 1))
    amps, k = [], 1
    while (k + 1) * period <= t[-1] - smoothing:
        m = (t >= k * period) & (t < (k + 1) * period)
        amps.append(0.5 * (smooth[m].max() - smooth[m].min()))
        k += 1
    return float(np.mean(amps)) if amps else float("nan")


def high_frequency_rms(t, y, start, smoothing=0.1):
    """RMS of y minus its moving average over `smoothing` seconds, over [start, end - smoothing]:
    the signal's roughness."""
    smooth = moving_average(y, window_samples(t, smoothing, 1))
    m = (t >= start) & (t <= t[-1] - smoothing)
    return float(np.sqrt(np.mean((y[m] - smooth[m]) ** 2)))


def centred_crests(t, y, period, whole_window=True):
    """(time, value) of every sample of y that is the largest within half a period on either side
    (the first of equal ones), with that whole window inside the record. Unlike period_maxima, a
    crest near k T is found once, whatever the phase: a window edge cannot pick a crest's flank.
    whole_window=False also takes the crests whose window the record's ends cut (a record a few
    periods long, such as Bouscasse's 2.45 T), the window then the part inside the record; the
    record's first and last samples never count, so that a record which starts or ends on a flank
    does not make that flank a crest."""
    crests = []
    for i in range(len(t)):
        if whole_window and (t[i] - 0.5 * period < t[0] or t[i] + 0.5 * period > t[-1]):
            continue
        if not whole_window and i in (0, len(t) - 1):
            continue
        m = np.flatnonzero(np.abs(t - t[i]) <= 0.5 * period)
        if m[int(np.argmax(y[m]))] == i:
            crests.append((float(t[i]), float(y[i])))
    return crests


def crests_against(t, y, t_ref, y_ref, period, whole_window=True):
    """Each crest of the reference (centred_crests, with its whole_window) against the run's largest
    sample within a quarter period of it; the crests whose quarter-period window the run covers, as
    JSON rows."""
    rows = []
    for at, value in centred_crests(t_ref, y_ref, period, whole_window):
        m = np.abs(t - at) <= 0.25 * period
        if at - 0.25 * period < t[0] or at + 0.25 * period > t[-1] or not m.any():
            continue
        k = int(np.argmax(y[m]))
        rows.append({"reference_time_s": at, "reference_peak": value, "time_s": float(t[m][k]),
                     "peak": float(y[m][k]), "relative_error": float(y[m][k] / value - 1.0) if value else None})
    return rows


def local_extrema(t, smooth, samples, pick):
    """Times and values of the samples of `smooth` that are the `pick` (np.max or np.min) of the
    samples // 2 samples on either side, at least `samples` from either end. A run of adjacent
    samples that tie (a crest the running mean makes flat) is one extremum, at its first sample."""
    times, values, last = [], [], None
    for i in range(samples, len(smooth) - samples):
        if smooth[i] != pick(smooth[i - samples // 2:i + samples // 2 + 1]):
            continue
        if last != i - 1 or smooth[i] != smooth[last]:
            times.append(t[i])
            values.append(float(smooth[i]))
        last = i
    return times, values


def upward_crossing_period(t, y, hysteresis=0.0):
    """Mean spacing of the upward zero crossings of y - mean(y) (linear interpolation); crossing times.

    With hysteresis h > 0 (a fraction of max |y - mean|) a crossing counts only when y was below -h
    before it and rises above +h after it, with no dip below -h between: the last upward crossing
    of such a swing is taken, so noise around zero adds none.
    """
    y = y - np.mean(y)
    h = hysteresis * float(np.max(np.abs(y))) if len(y) else 0.0
    times, armed, crossing = [], h == 0.0, None
    for i in range(len(y) - 1):
        if y[i] < -h:
            armed, crossing = True, None
        if y[i] < 0 <= y[i + 1]:
            crossing = t[i] - y[i] * (t[i + 1] - t[i]) / (y[i + 1] - y[i])
        risen = y[i + 1] > h if h > 0 else y[i + 1] >= 0
        if armed and crossing is not None and risen:
            times.append(float(crossing))
            armed, crossing = h == 0.0, None
    return (float(np.mean(np.diff(times))) if len(times) > 1 else None), times


# ---------------------------------------------------------------- impacts

def impact_figures(t, p, t0, t1, bin_s=BIN):
    """An impact over [t0, t1]: the impulse (the trapezoidal integral of p, Pa s), its centroid
    time (s), the largest mean over bins of bin_s seconds at multiples of bin_s (as the
    experiment's 5 ms envelopes are binned) and its bin's centre, and the largest sample and its time."""
    t, p = np.asarray(t, dtype=float), np.asarray(p, dtype=float)
    inside = (t >= t0) & (t <= t1)
    tw, pw = t[inside], p[inside]
    impulse = trapezoid(pw, tw)
    bin_of = np.floor(tw / bin_s)
    keys = np.unique(bin_of)
    means = np.array([pw[bin_of == k].mean() for k in keys])
    best, top = int(np.argmax(means)), int(np.argmax(pw))
    return {"impulse": impulse, "centroid": trapezoid(tw * pw, tw) / impulse if impulse else math.nan,
            "envelope": float(means[best]), "envelope_at": float((keys[best] + 0.5) * bin_s),
            "peak": float(pw[top]), "peak_at": float(tw[top])}


# ---------------------------------------------------------------- against a reference

def bins(t, t0, t1, width):
    """The width-wide bins over [t0, t1]: each sample's bin index, which samples fall in one, and
    the bin centres."""
    edges = np.arange(t0, t1 + 0.5 * width, width)
    index = np.digitize(t, edges) - 1
    inside = (index >= 0) & (index < len(edges) - 1)
    return index, inside, 0.5 * (edges[1:] + edges[:-1])


def bin_mean(t, y, t0, t1, width=BIN):
    """Mean of each width-wide bin over [t0, t1]: (bin centres, means) of the bins with samples."""
    index, inside, centres = bins(t, t0, t1, width)
    sums = np.bincount(index[inside], weights=y[inside], minlength=len(centres))
    counts = np.bincount(index[inside], minlength=len(centres))
    filled = counts > 0
    return centres[filled], sums[filled] / counts[filled]


def bin_max(t, y, t0, t1, width=BIN):
    """Largest sample of each width-wide bin over [t0, t1]: the upper envelope of a min/max record."""
    index, inside, centres = bins(t, t0, t1, width)
    out = np.full(len(centres), -np.inf)
    np.maximum.at(out, index[inside], y[inside])
    filled = np.isfinite(out)
    return centres[filled], out[filled]


def rms_difference(t, y, t_ref, y_ref, t0, t1, binning=None):
    """RMS of (run - reference) over [t0, t1], both reduced into BIN-wide bins (means unless
    `binning` says otherwise), on the common bins; None without any."""
    binning = binning or bin_mean
    a_t, a = binning(t, y, t0, t1)
    b_t, b = binning(t_ref, y_ref, t0, t1)
    common, ia, ib = np.intersect1d(np.round(a_t, 6), np.round(b_t, 6), return_indices=True)
    if len(common) == 0:
        return None
    return float(np.sqrt(np.mean((a[ia] - b[ib]) ** 2)))


def rms_at_points(t, y, t_ref, y_ref, t0, t1):
    """RMS of (run - reference) at the reference's own times within [t0, t1], the run interpolated
    linearly there: for sparse digitised points (Faltinsen's about 17 a second, Bouscasse's 12),
    which BIN-wide bins would leave one or none to a bin; None without any."""
    m = (t_ref >= t0) & (t_ref <= t1)
    if not m.any():
        return None
    return float(np.sqrt(np.mean((np.interp(t_ref[m], t, y) - y_ref[m]) ** 2)))


def envelope_rms_difference(t, y, t_ref, y_ref, t0, t1):
    """RMS of (run - reference) upper envelopes: the largest sample of each 5 ms bin of both, on the
    common bins; the SPHERIC file is such a min/max envelope, so this compares like with like."""
    return rms_difference(t, y, t_ref, y_ref, t0, t1, binning=bin_max)


def best_lag(t, y, t_ref, y_ref, t0, t1, max_lag):
    """Lag (s) that maximises the correlation of run(t) and reference(t - lag) over [t0, t1]."""
    grid = np.arange(t0, t1, BIN)
    ref = np.interp(grid, t_ref, y_ref)
    ref = ref - ref.mean()
    best, best_corr = 0.0, -np.inf
    for lag in np.arange(-max_lag, max_lag + 0.5 * BIN, BIN):
        run = np.interp(grid + lag, t, y)
        run = run - run.mean()
        corr = float(np.dot(run, ref) / (np.linalg.norm(run) * np.linalg.norm(ref) + 1e-300))
        if corr > best_corr:
            best, best_corr = float(lag), corr
    return {"lag_s": round(best, 4), "correlation": round(best_corr, 4)}


def fit_harmonics(t, y, omegas):
    """Least squares y = c + sum_k (a_k sin(w_k t) + b_k cos(w_k t)); amplitude and phase of each w_k
    (y_k = amplitude sin(w_k t + phase), phase in degrees)."""
    columns = [np.ones_like(t)]
    for w in omegas:
        columns += [np.sin(w * t), np.cos(w * t)]
    coef, *_ = np.linalg.lstsq(np.column_stack(columns), y, rcond=None)
    out = {"mean": float(coef[0])}
    for k, w in enumerate(omegas):
        a, b = coef[1 + 2 * k], coef[2 + 2 * k]
        out[f"omega_{w:.4f}"] = {"amplitude": float(math.hypot(a, b)), "phase_deg": float(math.degrees(math.atan2(b, a)))}
    return out


# ---------------------------------------------------------------- still water

def step_alternation_rms(y):
    """RMS of y_n - (y_{n-1} + y_{n+1}) / 2 over a series sampled every step: 0 for a straight
    line, 2 |a| for a pure step-to-step alternation a (-1)^n."""
    y = np.asarray(y, dtype=float)
    if len(y) < 3:
        return float("nan")
    return float(np.sqrt(np.mean((y[1:-1] - 0.5 * (y[:-2] + y[2:])) ** 2)))


def rms_speed(kinetic_energy, mass):
    """The RMS speed of a set of particles of total mass `mass` from their kinetic energy,
    sqrt(2 KE / M)."""
    return np.sqrt(2.0 * np.asarray(kinetic_energy, dtype=float) / mass)

