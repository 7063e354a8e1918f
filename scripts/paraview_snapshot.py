"""Draws one output time of an mpslosh run with ParaView and saves it as a PNG: the fluid and wall
particles coloured by pressure and the tank outline in black (output.fields must hold kind), in the frame fields.xmf
was written in (output.frame: the earth frame by default, so the tank stands where it was).

  scripts/paraview_snapshot.py OUTPUT_DIR [--time T] [--png FILE] [--size W H] [--range PMIN PMAX]

Run it with any python3 that can import ParaView (Debian's python3-paraview; pvpython too): without a
display it starts itself again under `xvfb-run -a`. --time picks the output nearest T (default: the
last); --png defaults to OUTPUT_DIR/snapshot_<time>s.png. The camera looks along +y at the x-z plane
(the plane of a 2D run, and the plane of most sloshing motions), slightly from above in 3D.
"""
import argparse
import os
import shutil
import subprocess
import sys


def parse_args(argv):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("run", help="an output folder holding fields.xmf")
    ap.add_argument("--time", type=float, help="the output time to draw, s (default: the last)")
    ap.add_argument("--png", help="the PNG to write (default: RUN/snapshot_<time>s.png)")
    ap.add_argument("--size", type=int, nargs=2, default=[1280, 720], metavar=("W", "H"))
    ap.add_argument("--range", type=float, nargs=2, metavar=("PMIN", "PMAX"),
                    help="pressure colour range, Pa (default: the fluid's range at that time)")
    return ap.parse_args(argv)


def rerun_under_xvfb():
    """Without an X display, run this script again under xvfb-run (the Debian ParaView renders through X)."""
    if os.environ.get("DISPLAY") or os.environ.get("MPSLOSH_SNAPSHOT_CHILD"):
        return
    xvfb = shutil.which("xvfb-run")
    if xvfb is None:
        sys.exit("paraview_snapshot.py: no X display and no xvfb-run (scripts/install-deps.sh installs xvfb)")
    env = dict(os.environ, MPSLOSH_SNAPSHOT_CHILD="1")
    sys.exit(subprocess.call([xvfb, "-a", "-s", "-screen 0 1920x1080x24", sys.executable] + sys.argv, env=env))


def main(argv):
    args = parse_args(argv)
    rerun_under_xvfb()
    from paraview import simple
    path = os.path.abspath(os.path.join(args.run, "fields.xmf"))
    if not os.path.exists(path):
        sys.exit(f"paraview_snapshot.py: no fields.xmf in {args.run} (a run writes it with output.every > 0)")
    reader = simple.Xdmf3ReaderS(FileName=[path])
    times = list(reader.TimestepValues or [0.0])
    time = times[-1] if args.time is None else min(times, key=lambda t: abs(t - args.time))
    view = simple.CreateView("RenderView")
    view.ViewSize = list(args.size)
    view.ViewTime = time
    view.UseColorPaletteForBackground = 0
    view.Background = [1, 1, 1]
    view.OrientationAxesVisibility = 0
    # the grids apart (a composite of pieces with and without a pressure is drawn uncoloured):
    # fluid (kind 0, 1) and wall particles (kind 2, 3) by threshold, the tank by its cell type
    simple.UpdatePipeline(time=time, proxy=reader)
    lut = simple.GetColorTransferFunction("pressure")
    lut.ApplyPreset("Jet", True)
    fluid = simple.Threshold(Input=reader, Scalars=["POINTS", "kind"], LowerThreshold=0, UpperThreshold=1)
    wall = simple.Threshold(Input=reader, Scalars=["POINTS", "kind"], LowerThreshold=2, UpperThreshold=3)
    tank = simple.ExtractCellsByType(Input=reader, CellTypes=["Quad", "Hexahedron"])
    simple.UpdatePipeline(time=time, proxy=fluid)
    low, high = args.range or fluid.PointData["pressure"].GetRange()
    for part, size in ((fluid, 3), (wall, 2)):
        shown = simple.Show(part, view)
        shown.SetRepresentationType("Points")
        shown.PointSize = size
        simple.ColorBy(shown, ("POINTS", "pressure"))
    lut.AutomaticRescaleRangeMode = "Never"
    lut.RescaleTransferFunction(low, high)
    shown.SetScalarBarVisibility(view, True)
    bar = simple.GetScalarBar(lut, view)
    bar.Title, bar.ComponentTitle, bar.TitleColor, bar.LabelColor = "pressure (Pa)", "", [0, 0, 0], [0, 0, 0]
    outline = simple.Show(tank, view)
    outline.SetRepresentationType("Wireframe")
    outline.ColorArrayName = ["POINTS", ""]
    outline.AmbientColor = outline.DiffuseColor = [0, 0, 0]
    outline.LineWidth = 2
    text = simple.Text(Text=f"t = {time:.3f} s")
    label = simple.Show(text, view)
    label.Color, label.FontSize, label.WindowLocation = [0, 0, 0], 14, "Upper Left Corner"
    view.CameraPosition = [0, -1, 0.25]
    view.CameraFocalPoint = [0, 0, 0]
    view.CameraViewUp = [0, 0, 1]
    view.ResetCamera()
    simple.Render(view)
    png = args.png or os.path.join(args.run, f"snapshot_{time:.3f}s.png")
    simple.SaveScreenshot(png, view, ImageResolution=list(args.size))
    print(f"paraview_snapshot.py: t = {time:.4f} s, pressure {low:.0f} to {high:.0f} Pa -> {png}")


if __name__ == "__main__":
    main(sys.argv[1:])
