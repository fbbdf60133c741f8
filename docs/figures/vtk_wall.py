#!/usr/bin/env python3
"""docs/figures/vtk_wall.png: a passive wall's ParaView files drawn by VTK.

Runs a small passive wall (condition B, 12 particle sizes high) with
output.vtk at d/H = 0.05 into OUT (default out/vtk-figure), reads the
frame's particles, contacts and boundaries back and renders them as
ParaView would show them: the particles coloured by the magnitude of their
displacement since the wall started, the contact network as tubes whose
width grows with the normal force, the wall and the container grey.

  xvfb-run -a /usr/bin/python3 docs/figures/vtk_wall.py build/rampart \
      docs/figures/vtk_wall.png

(Debian's VTK renders through X; xvfb-run gives it a virtual display.)
"""

import json
import os
import subprocess
import sys

import vtk


def read(path):
    reader = vtk.vtkXMLPolyDataReader()
    reader.SetFileName(path)
    reader.Update()
    return reader.GetOutput()


def lookup(ranges, colours):
    """A colour table through `colours` (RGB 0-1) over `ranges`."""
    ctf = vtk.vtkColorTransferFunction()
    lo, hi = ranges
    for i, c in enumerate(colours):
        ctf.AddRGBPoint(lo + (hi - lo) * i / (len(colours) - 1), *c)
    table = vtk.vtkLookupTable()
    table.SetNumberOfTableValues(256)
    table.Build()
    for i in range(256):
        table.SetTableValue(i, *ctf.GetColor(lo + (hi - lo) * i / 255.0), 1.0)
    table.SetRange(lo, hi)
    return table


def scalar_bar(table, title, x, label_format):
    bar = vtk.vtkScalarBarActor()
    bar.SetLookupTable(table)
    bar.SetTitle(title)
    bar.SetNumberOfLabels(5)
    bar.SetOrientationToHorizontal()
    bar.SetTextPositionToPrecedeScalarBar()
    bar.SetPosition(x, 0.01)
    bar.SetWidth(0.38)
    bar.SetHeight(0.135)
    bar.SetLabelFormat(label_format)
    for prop in (bar.GetTitleTextProperty(), bar.GetLabelTextProperty()):
        prop.SetColor(0.1, 0.1, 0.1)
        prop.SetFontSize(17)
        prop.ItalicOff()
        prop.ShadowOff()
        prop.BoldOff()
    bar.SetUnconstrainedFontSize(True)
    return bar


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    rampart, png = sys.argv[1], sys.argv[2]
    out = sys.argv[3] if len(sys.argv) > 3 else "out/vtk-figure"
    source = os.path.dirname(os.path.dirname(os.path.dirname(
        os.path.abspath(__file__))))
    subprocess.run([rampart, "dem", "wall", "--case",
                    os.path.join(source, "cases/wall.toml"),
                    "--set", "wall.height_particles=12",
                    "--set", "wall.width_ratio=3",
                    "--set", "wall.travel_dH=0.06",
                    "--set", "output.snapshots=[0.05]",
                    "--set", "output.vtk=true",
                    "--force", "--out", out], check=True)
    summary = json.load(open(os.path.join(out, "summary.json")))
    frame = summary["vtk"]["frames"][-1]
    particles, contacts, bounds = (read(os.path.join(out, f))
                                   for f in frame["files"])

    # Particles: the displacement's magnitude, a cell array of its own.
    disp = particles.GetCellData().GetArray("displacement")
    size = vtk.vtkDoubleArray()
    size.SetName("displacement_magnitude")
    for i in range(disp.GetNumberOfTuples()):
        x, y, _ = disp.GetTuple3(i)
        size.InsertNextValue((x * x + y * y) ** 0.5)
    particles.GetCellData().AddArray(size)
    particles.GetCellData().SetActiveScalars("displacement_magnitude")
    d_table = lookup((0.0, size.GetRange()[1]), [(0.23, 0.30, 0.75), (0.55, 0.75, 0.96),
                                       (0.96, 0.90, 0.75), (0.93, 0.55, 0.38),
                                       (0.70, 0.02, 0.15)])
    p_map = vtk.vtkPolyDataMapper()
    p_map.SetInputData(particles)
    p_map.SetScalarModeToUseCellData()
    p_map.SetLookupTable(d_table)
    p_map.UseLookupTableScalarRangeOn()
    p_actor = vtk.vtkActor()
    p_actor.SetMapper(p_map)
    edges = vtk.vtkPolyDataMapper()
    edges.SetInputData(particles)
    edges.ScalarVisibilityOff()
    e_actor = vtk.vtkActor()
    e_actor.SetMapper(edges)
    e_actor.GetProperty().SetRepresentationToWireframe()
    e_actor.GetProperty().SetColor(0.35, 0.35, 0.35)
    e_actor.GetProperty().SetLineWidth(0.6)

    # Contacts: the normal force as point data (each line has its own two
    # points), tubes as wide as the force and darker the stronger, both
    # saturating at the 98th percentile so that the few strongest contacts
    # at the toe do not make every other chain a hairline.
    to_points = vtk.vtkCellDataToPointData()
    to_points.SetInputData(contacts)
    to_points.Update()
    force = to_points.GetOutput()
    fn = force.GetPointData().GetArray("normal_force")
    values = sorted(fn.GetValue(i) for i in range(fn.GetNumberOfTuples()))
    f_hi = values[int(0.98 * (len(values) - 1))]
    d = summary["particle_size"]
    radius = vtk.vtkDoubleArray()
    radius.SetName("tube_radius")
    for i in range(fn.GetNumberOfTuples()):
        radius.InsertNextValue(d * (0.01 + 0.17 * min(fn.GetValue(i) / f_hi,
                                                      1.0)))
    force.GetPointData().AddArray(radius)
    force.GetPointData().SetActiveScalars("tube_radius")
    tubes = vtk.vtkTubeFilter()
    tubes.SetInputData(force)
    tubes.SetVaryRadiusToVaryRadiusByAbsoluteScalar()
    tubes.SetNumberOfSides(8)
    tubes.CappingOn()
    f_table = lookup((0.0, f_hi), [(0.62, 0.62, 0.62), (0.0, 0.0, 0.0)])
    c_map = vtk.vtkPolyDataMapper()
    c_map.SetInputConnection(tubes.GetOutputPort())
    c_map.SetScalarModeToUsePointFieldData()
    c_map.SelectColorArray("normal_force")
    c_map.SetLookupTable(f_table)
    c_map.UseLookupTableScalarRangeOn()
    c_actor = vtk.vtkActor()
    c_actor.SetMapper(c_map)

    b_map = vtk.vtkPolyDataMapper()
    b_map.SetInputData(bounds)
    b_map.ScalarVisibilityOff()
    b_actor = vtk.vtkActor()
    b_actor.SetMapper(b_map)
    b_actor.GetProperty().SetColor(0.62, 0.62, 0.62)
    b_actor.GetProperty().SetLineWidth(3)

    renderer = vtk.vtkRenderer()
    renderer.SetBackground(1, 1, 1)
    for actor in (b_actor, p_actor, e_actor, c_actor):
        renderer.AddActor(actor)
    renderer.AddViewProp(scalar_bar(d_table, "displacement since the wall "
                                    "started (m)", 0.07, "%.2f"))
    renderer.AddViewProp(scalar_bar(f_table, "contact normal force (N/m; "
                                    "black from the 98th percentile)", 0.55,
                                    "%.0f"))
    title = vtk.vtkTextActor()
    title.SetInput("passive wall, condition B, d/H = %.3f: %s and %s"
                   % (frame["d_over_H"], frame["files"][0], frame["files"][1]))
    title.GetTextProperty().SetFontSize(20)
    title.GetTextProperty().SetColor(0.1, 0.1, 0.1)
    title.GetTextProperty().SetBackgroundColor(1, 1, 1)
    title.GetTextProperty().SetBackgroundOpacity(1.0)
    renderer.AddViewProp(title)

    # The backfill, a particle size of the wall and the base around it,
    # fills the view between the title and the colour bars (the walls
    # reach far higher than the trimmed backfill).
    width, height = 1500, 760
    top, bottom = 56, 124  # pixels kept for the title and the bars
    x0, x1, y0, y1, _, _ = particles.GetBounds()
    x0, x1, y0, y1 = x0 - 1.5 * d, x1 + 1.2 * d, y0 - 1.2 * d, y1 + 0.6 * d
    pixels = min((width - 40) / (x1 - x0), (height - top - bottom) / (y1 - y0))
    scale = 0.5 * height / pixels  # half the view's height, m
    cx = 0.5 * (x0 + x1)
    cy = 0.5 * (y0 + y1) - 0.5 * (bottom - top) / pixels
    camera = renderer.GetActiveCamera()
    camera.ParallelProjectionOn()
    camera.SetFocalPoint(cx, cy, 0)
    camera.SetPosition(cx, cy, 10 * (x1 - x0))
    camera.SetViewUp(0, 1, 0)
    camera.SetParallelScale(scale)
    title.SetPosition(20, height - 34)

    window = vtk.vtkRenderWindow()
    window.SetOffScreenRendering(1)
    window.SetMultiSamples(8)
    window.SetSize(width, height)
    window.AddRenderer(renderer)
    window.Render()
    grab = vtk.vtkWindowToImageFilter()
    grab.SetInput(window)
    grab.Update()
    writer = vtk.vtkPNGWriter()
    writer.SetFileName(png)
    writer.SetInputConnection(grab.GetOutputPort())
    writer.Write()
    print("wrote " + png)


if __name__ == "__main__":
    main()
