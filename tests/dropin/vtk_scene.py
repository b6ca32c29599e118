#!/usr/bin/env python3
"""Renders a lit sphere and a volume with Debian's VTK (python3-vtk9), offscreen
under GLX, and writes the image as a PNG. VTK's OpenGL2 backend loads
libGLEW.so.2.2 and calls glewInit; the script prints which libGLEW the
process mapped, so the caller can tell the stock library from ours.

vtk_scene.py OUT.png
"""
import sys

import vtk

SIZE = 160


def sphere_actor():
    source = vtk.vtkSphereSource()
    source.SetThetaResolution(48)
    source.SetPhiResolution(48)
    source.SetCenter(-0.6, 0.0, 0.0)
    source.SetRadius(0.5)
    mapper = vtk.vtkPolyDataMapper()
    mapper.SetInputConnection(source.GetOutputPort())
    actor = vtk.vtkActor()
    actor.SetMapper(mapper)
    actor.GetProperty().SetColor(0.9, 0.5, 0.2)
    actor.GetProperty().SetSpecular(0.6)
    actor.GetProperty().SetSpecularPower(30)
    return actor


def volume():
    # A radial density, sampled on a 32^3 grid: a closed form, no data file.
    field = vtk.vtkSphere()
    field.SetRadius(0.0)
    field.SetCenter(0.6, 0.0, 0.0)
    sample = vtk.vtkSampleFunction()
    sample.SetImplicitFunction(field)
    sample.SetSampleDimensions(32, 32, 32)
    sample.SetModelBounds(0.1, 1.1, -0.5, 0.5, -0.5, 0.5)
    sample.SetOutputScalarTypeToFloat()
    sample.ComputeNormalsOff()
    color = vtk.vtkColorTransferFunction()
    color.AddRGBPoint(0.0, 1.0, 1.0, 0.9)
    color.AddRGBPoint(0.25, 0.2, 0.4, 1.0)
    opacity = vtk.vtkPiecewiseFunction()
    opacity.AddPoint(0.0, 0.8)
    opacity.AddPoint(0.25, 0.0)
    prop = vtk.vtkVolumeProperty()
    prop.SetColor(color)
    prop.SetScalarOpacity(opacity)
    prop.SetInterpolationTypeToLinear()
    mapper = vtk.vtkGPUVolumeRayCastMapper()
    mapper.SetInputConnection(sample.GetOutputPort())
    vol = vtk.vtkVolume()
    vol.SetMapper(mapper)
    vol.SetProperty(prop)
    return vol


def mapped_libglew():
    with open("/proc/self/maps", encoding="utf-8") as maps:
        paths = {line.split()[-1] for line in maps if "libGLEW" in line}
    return sorted(paths)


def main(argv):
    if len(argv) != 2:
        sys.exit(__doc__)
    renderer = vtk.vtkRenderer()
    renderer.SetBackground(0.1, 0.1, 0.15)
    renderer.AddActor(sphere_actor())
    renderer.AddVolume(volume())
    renderer.ResetCamera()
    window = vtk.vtkRenderWindow()
    window.SetOffScreenRendering(1)
    window.SetMultiSamples(0)
    window.SetSize(SIZE, SIZE)
    window.AddRenderer(renderer)
    window.Render()
    grab = vtk.vtkWindowToImageFilter()
    grab.SetInput(window)
    grab.ReadFrontBufferOff()
    grab.Update()
    image = grab.GetOutput()
    scalars = image.GetPointData().GetScalars()
    background = scalars.GetTuple(0)
    lit = sum(1 for i in range(scalars.GetNumberOfTuples()) if scalars.GetTuple(i) != background)
    writer = vtk.vtkPNGWriter()
    writer.SetFileName(argv[1])
    writer.SetInputData(image)
    writer.Write()
    print(f"vtk_scene: {argv[1]}: {SIZE}x{SIZE}, {lit} pixels not background; "
          f"libGLEW mapped: {' '.join(mapped_libglew())}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
