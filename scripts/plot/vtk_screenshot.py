"""A ParaView-style view of an exported run (`buoyscope simulate --export vtk`), rendered with
VTK's own pipeline (python3-vtk9, offscreen; pvpython is not in Debian): the free surface
coloured by elevation (cool-to-warm, scalar bar), the hull as a translucent surface, the wetted
panels coloured by pressure (second scalar bar), the pendulum arm and bob, the grid outline and
axes, on ParaView's grey-blue gradient background. Reads one frame of RUN_DIR/vtk/run.pvd.

    xvfb-run -a /usr/bin/python3 scripts/plot/vtk_screenshot.py RUN_DIR --time T --out PNG

(xvfb-run: Debian's VTK renders through GLX, offscreen inside the virtual display.)"""
import argparse
import os
import sys
import xml.etree.ElementTree as ET

import vtk


def reader(path):
    r = vtk.vtkXMLPolyDataReader()
    r.SetFileName(path)
    r.Update()
    if r.GetErrorCode():
        raise SystemExit(f"{path}: VTK could not read it")
    return r


def cool_to_warm(lo, hi):
    """ParaView's default diverging map (Moreland), as a colour transfer function."""
    ctf = vtk.vtkColorTransferFunction()
    ctf.SetColorSpaceToDiverging()
    ctf.AddRGBPoint(lo, 0.231, 0.298, 0.753)
    ctf.AddRGBPoint(hi, 0.706, 0.016, 0.150)
    return ctf


def scalar_bar(lut, title, x):
    bar = vtk.vtkScalarBarActor()
    bar.SetLookupTable(lut)
    bar.SetTitle(title)
    bar.SetNumberOfLabels(5)
    bar.SetLabelFormat("%-#6.3g")
    bar.SetPosition(x, 0.08)
    bar.SetWidth(0.07)
    bar.SetHeight(0.55)
    for p in (bar.GetTitleTextProperty(), bar.GetLabelTextProperty()):
        p.SetColor(1, 1, 1)
        p.SetFontSize(14)
        p.ShadowOff()
        p.ItalicOff()
    return bar


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("run_dir")
    ap.add_argument("--time", type=float, default=None, help="frame time (default: the last)")
    ap.add_argument("--out", required=True)
    ap.add_argument("--size", default="1280x720")
    ap.add_argument("--title", default=None, help="caption (default: the run folder's name)")
    a = ap.parse_args()
    vdir = os.path.join(a.run_dir, "vtk")
    sets = [(float(d.get("timestep")), d.get("name"), d.get("file"))
            for d in ET.parse(vdir + "/run.pvd").getroot().iter("DataSet")]
    times = sorted({s[0] for s in sets})
    t = times[-1] if a.time is None else min(times, key=lambda x: abs(x - a.time))
    files = {name: os.path.join(vdir, f) for tt, name, f in sets if tt == t}

    ren = vtk.vtkRenderer()
    ren.GradientBackgroundOn()
    ren.SetBackground(0.32, 0.34, 0.43)  # ParaView's default gradient
    ren.SetBackground2(0.0, 0.0, 0.16)

    surf = reader(files["surface"]).GetOutput()
    surf.GetPointData().SetActiveScalars("elevation")
    lo, hi = surf.GetPointData().GetArray("elevation").GetRange()
    m = max(abs(lo), abs(hi), 1e-6)
    lut_e = cool_to_warm(-m, m)
    sm = vtk.vtkPolyDataMapper()
    sm.SetInputData(surf)
    sm.SetLookupTable(lut_e)
    sm.SetScalarRange(-m, m)
    sm.SetScalarModeToUsePointFieldData()
    sm.SelectColorArray("elevation")
    sa = vtk.vtkActor()
    sa.SetMapper(sm)
    sa.GetProperty().SetOpacity(0.85)
    ren.AddActor(sa)
    edges = vtk.vtkExtractEdges()
    edges.SetInputData(surf)
    em = vtk.vtkPolyDataMapper()
    em.SetInputConnection(edges.GetOutputPort())
    em.ScalarVisibilityOff()
    ea = vtk.vtkActor()
    ea.SetMapper(em)
    ea.GetProperty().SetColor(0.85, 0.9, 1.0)
    ea.GetProperty().SetOpacity(0.15)
    ren.AddActor(ea)

    hull = reader(files["hull"]).GetOutput()
    hm = vtk.vtkPolyDataMapper()
    hm.SetInputData(hull)
    hm.ScalarVisibilityOff()
    ha = vtk.vtkActor()
    ha.SetMapper(hm)
    ha.GetProperty().SetColor(0.9, 0.9, 0.9)
    ha.GetProperty().SetOpacity(0.35)
    ren.AddActor(ha)

    wet = reader(files["wetted"]).GetOutput()
    plo, phi = wet.GetCellData().GetArray("pressure").GetRange()
    lut_p = vtk.vtkLookupTable()
    lut_p.SetHueRange(0.667, 0.0)  # blue -> red ("Rainbow Uniform"-like)
    lut_p.SetRange(plo, phi)
    lut_p.Build()
    wm = vtk.vtkPolyDataMapper()
    wm.SetInputData(wet)
    wm.SetScalarModeToUseCellFieldData()
    wm.SelectColorArray("pressure")
    wm.SetLookupTable(lut_p)
    wm.SetScalarRange(plo, phi)
    wa = vtk.vtkActor()
    wa.SetMapper(wm)
    ren.AddActor(wa)

    pend = reader(files["pendulum"]).GetOutput()
    if pend.GetNumberOfPoints() == 2:
        tube = vtk.vtkTubeFilter()
        tube.SetInputData(pend)
        tube.SetRadius(0.008)
        tube.SetNumberOfSides(16)
        tm = vtk.vtkPolyDataMapper()
        tm.SetInputConnection(tube.GetOutputPort())
        tm.ScalarVisibilityOff()
        ta = vtk.vtkActor()
        ta.SetMapper(tm)
        ta.GetProperty().SetColor(0.75, 0.75, 0.8)
        ren.AddActor(ta)
        bob = vtk.vtkSphereSource()
        bob.SetCenter(pend.GetPoint(1))
        bob.SetRadius(0.03)
        bob.SetThetaResolution(24)
        bob.SetPhiResolution(16)
        bm = vtk.vtkPolyDataMapper()
        bm.SetInputConnection(bob.GetOutputPort())
        ba = vtk.vtkActor()
        ba.SetMapper(bm)
        ba.GetProperty().SetColor(0.85, 0.2, 0.1)
        ren.AddActor(ba)

    if "sources" in files:  # the free-surface source points (weak-scatterer)
        src = reader(files["sources"]).GetOutput()
        pm = vtk.vtkPolyDataMapper()
        pm.SetInputData(src)
        pm.ScalarVisibilityOff()
        pa = vtk.vtkActor()
        pa.SetMapper(pm)
        pa.GetProperty().SetColor(1.0, 0.95, 0.6)
        pa.GetProperty().SetPointSize(2.5)
        pa.GetProperty().SetRepresentationToPoints()
        ren.AddActor(pa)

    outline = vtk.vtkOutlineFilter()
    outline.SetInputData(surf)
    om = vtk.vtkPolyDataMapper()
    om.SetInputConnection(outline.GetOutputPort())
    oa = vtk.vtkActor()
    oa.SetMapper(om)
    oa.GetProperty().SetColor(1, 1, 1)
    ren.AddActor(oa)

    ren.AddActor2D(scalar_bar(lut_e, "elevation [m]", 0.90))
    ren.AddActor2D(scalar_bar(lut_p, "pressure [Pa]", 0.80))
    text = vtk.vtkTextActor()
    title = a.title or os.path.basename(os.path.abspath(a.run_dir))
    text.SetInput(f"{title}   t = {t:.2f} s")
    text.GetTextProperty().SetFontSize(18)
    text.GetTextProperty().SetColor(1, 1, 1)
    text.SetDisplayPosition(12, 12)
    ren.AddActor2D(text)

    w, h = (int(v) for v in a.size.split("x"))
    win = vtk.vtkRenderWindow()
    win.SetOffScreenRendering(1)
    win.SetSize(w, h)
    win.SetMultiSamples(8)
    win.AddRenderer(ren)
    axes = vtk.vtkAxesActor()
    marker = vtk.vtkOrientationMarkerWidget()
    marker.SetOrientationMarker(axes)
    interactor = vtk.vtkRenderWindowInteractor()
    interactor.SetRenderWindow(win)
    marker.SetInteractor(interactor)
    marker.SetViewport(0.0, 0.06, 0.14, 0.26)
    marker.SetEnabled(1)
    marker.InteractiveOff()

    cam = ren.GetActiveCamera()
    x, y, z = hull.GetCenter()
    cam.SetFocalPoint(x, y, z - 0.05)
    cam.SetPosition(x + 1.9, y - 2.6, z + 1.45)
    cam.SetViewUp(0, 0, 1)
    ren.ResetCameraClippingRange()
    cam.Zoom(1.0)
    win.Render()
    grab = vtk.vtkWindowToImageFilter()
    grab.SetInput(win)
    grab.ReadFrontBufferOff()
    grab.Update()
    png = vtk.vtkPNGWriter()
    png.SetFileName(a.out)
    png.SetInputConnection(grab.GetOutputPort())
    png.Write()
    print(f"wrote {a.out} (t = {t} s, {len(files)} pieces)")


if __name__ == "__main__":
    sys.exit(main())
