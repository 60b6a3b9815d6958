"""Renders a raw uint8 volume with VTK's CPU ray caster the way `lwv render` does, and prints the
median frame time as JSON. Usage: vtk_render.py VOLUME.raw TF.json OUT.png"""
import json
import re
import sys
import time

import numpy as np
import vtk
from vtk.util import numpy_support

path, tf_path, out = sys.argv[1:4]
dims = [int(v) for v in re.search(r"_(\d+)x(\d+)x(\d+)_", path).groups()]
data = np.fromfile(path, dtype=np.uint8)
image = vtk.vtkImageData()
image.SetDimensions(*dims)
image.GetPointData().SetScalars(numpy_support.numpy_to_vtk(data, deep=True, array_type=vtk.VTK_UNSIGNED_CHAR))

lo, hi = float(data.min()), float(data.max())
opacity, color = vtk.vtkPiecewiseFunction(), vtk.vtkColorTransferFunction()
for v, r, g, b, a in json.load(open(tf_path))["points"]:
    opacity.AddPoint(lo + v * (hi - lo), a)
    color.AddRGBPoint(lo + v * (hi - lo), r, g, b)
prop = vtk.vtkVolumeProperty()
prop.SetScalarOpacity(opacity)
prop.SetColor(color)
prop.SetScalarOpacityUnitDistance(1.0)  # opacity per voxel of path length, as lwv
prop.SetInterpolationTypeToLinear()
prop.ShadeOn()
prop.SetAmbient(0.3)
prop.SetDiffuse(0.7)
prop.SetSpecular(0.25)
prop.SetSpecularPower(32)

vtk.vtkMultiThreader.SetGlobalMaximumNumberOfThreads(2)
mapper = vtk.vtkFixedPointVolumeRayCastMapper()
mapper.SetInputData(image)
mapper.AutoAdjustSampleDistancesOff()
mapper.SetSampleDistance(0.5)
mapper.SetImageSampleDistance(1.0)
mapper.SetNumberOfThreads(2)
volume = vtk.vtkVolume()
volume.SetMapper(mapper)
volume.SetProperty(prop)

renderer = vtk.vtkRenderer()
renderer.AddVolume(volume)
renderer.ResetCamera()
camera = renderer.GetActiveCamera()
camera.Azimuth(30)
camera.Elevation(20)
camera.OrthogonalizeViewUp()
renderer.ResetCameraClippingRange()
window = vtk.vtkRenderWindow()
window.SetOffScreenRendering(1)
window.AddRenderer(renderer)
window.SetSize(800, 600)
window.Render()  # warm-up

times = []
for _ in range(7):
    volume.Modified()
    t = time.perf_counter()
    window.Render()
    times.append(time.perf_counter() - t)
times.sort()
grab = vtk.vtkWindowToImageFilter()
grab.SetInput(window)
writer = vtk.vtkPNGWriter()
writer.SetFileName(out)
writer.SetInputConnection(grab.GetOutputPort())
writer.Write()
print(json.dumps({"median_ms": 1000 * times[len(times) // 2], "vtk": vtk.vtkVersion.GetVTKVersion(),
                  "threads": mapper.GetNumberOfThreads()}))
