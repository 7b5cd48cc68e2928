#!/usr/bin/python3
"""Render the same tetrahedral mesh with VTK's unstructured-grid volume mappers and facetray.

Usage (Debian's python3 with python3-vtk9, under a virtual X server):
  xvfb-run -a /usr/bin/python3 tools/compare_vtk.py --out DIR [--facetray build/facetray]
      [--image-tets 20000] [--timing-tets 200000] [--frames 5] [--no-timing]

The mesh is made by VTK itself: a jittered point lattice in the box [0,2]x[0,1]x[0,1] with
points on the walls of two cylindrical bores along z, tetrahedralised by vtkDelaunay3D; the
tetrahedra whose centroid lies inside a bore are removed, so the mesh is non-convex and every
ray through a bore leaves and re-enters it. The point field `blobs` is a sum of Gaussians.
Everything is deterministic for a given --seed.

Image comparison (--size, default 512x512): VTK's vtkUnstructuredGridVolumeRayCastMapper
(Bunyk), vtkUnstructuredGridVolumeZSweepMapper and vtkProjectedTetrahedraMapper against
`facetray render` in linear sampling, all with one camera and one transfer function, on a
black background, without multisampling or FXAA. VTK's unstructured mappers read the scalar
opacity a as an attenuation coefficient a / unit_distance (a segment of length d keeps
exp(-a d / unit_distance) of the light), while facetray, like VTK's GPU and fixed-point
volume mappers, uses 1 - (1 - a)^(d / unit_distance). The comparison is made twice: with the
same opacity control points on both sides ("as given"), and with VTK's opacity points set to
-ln(1 - a) ("matched attenuation") so that both integrate the same extinction and what is left
is geometry and sampling.

Timing: each VTK mapper renders an orbit of --frames views after a warm-up frame on the
larger mesh; `facetray bench` renders the same scene. The median frame time of each is
printed beside the machine load.

Outputs under --out: the meshes (.vtu), the facetray scenes, PNG/EXR images, difference
images (x4), results.json and a Markdown table (results.md).
"""
import argparse
import json
import math
import os
import statistics
import subprocess
import sys
import time

import numpy as np
import vtk
from vtk.util.numpy_support import numpy_to_vtk, numpy_to_vtkIdTypeArray, vtk_to_numpy

BOX = np.array([2.0, 1.0, 1.0])
BORES = [((0.6, 0.5), 0.22), ((1.4, 0.5), 0.22)]  # (centre x, y), radius; axis along z
BLOBS = [  # centre, width, weight
    ((0.35, 0.3, 0.3), 0.25, 1.0),
    ((1.0, 0.7, 0.6), 0.30, 0.8),
    ((1.7, 0.25, 0.75), 0.22, 0.9),
    ((1.0, 0.15, 0.2), 0.35, 0.5),
]
# Transfer function over the normalised range [0, 1] of the field: [x, r, g, b] and [x, a].
COLORS = [[0.0, 0.23, 0.30, 0.75], [0.5, 0.87, 0.87, 0.87], [1.0, 0.71, 0.02, 0.15]]
OPACITY = [[0.0, 0.0], [0.25, 0.05], [0.6, 0.35], [1.0, 0.8]]
CAMERA = {"position": [3.6, 2.4, 3.3], "focal_point": [1.0, 0.5, 0.5], "up": [0, 1, 0], "fov_deg": 30}
THRESHOLDS = (2, 8, 32)  # in 1/255


def bore_distance(xy):
    """Smallest (distance to bore axis - radius) over the bores; negative inside a bore."""
    return np.min([np.hypot(xy[:, 0] - c[0], xy[:, 1] - c[1]) - r for c, r in BORES], axis=0)


def lattice_points(target_tets, rng):
    """Jittered lattice points outside the bores plus rings of points on the bore walls."""
    bore_fraction = sum(math.pi * r * r for _, r in BORES) / (BOX[0] * BOX[1])
    # About 7.7 tetrahedra per lattice point remain (Delaunay3D's ~6.3, plus the bore walls).
    points_wanted = target_tets / 7.7
    h = (BOX.prod() * (1 - bore_fraction) / points_wanted) ** (1 / 3)
    counts = np.maximum(2, np.round(BOX / h).astype(int) + 1)
    axes = [np.linspace(0, BOX[i], counts[i]) for i in range(3)]
    grid = np.stack(np.meshgrid(*axes, indexing="ij"), axis=-1).reshape(-1, 3)
    grid += rng.uniform(-0.25, 0.25, grid.shape) * h
    grid = grid[bore_distance(grid[:, :2]) > 0.5 * h]
    walls = []
    for (cx, cy), r in BORES:
        around = max(8, int(round(2 * math.pi * r / h)))
        angles = np.arange(around) * 2 * math.pi / around
        for k, z in enumerate(axes[2]):
            a = angles + (k % 2) * math.pi / around + rng.uniform(-0.1, 0.1, around) * 2 * math.pi / around
            walls.append(np.stack([cx + r * np.cos(a), cy + r * np.sin(a), np.full(around, z)], axis=1))
    return np.concatenate([grid] + walls), h


def blobs_field(points):
    value = np.zeros(len(points))
    for centre, width, weight in BLOBS:
        d2 = ((points - np.array(centre)) ** 2).sum(axis=1)
        value += weight * np.exp(-d2 / (2 * width * width))
    return value


def make_mesh(target_tets, seed):
    """A vtkUnstructuredGrid of tetrahedra filling the bored box, with the point field 'blobs'."""
    rng = np.random.default_rng(seed)
    points, _ = lattice_points(target_tets, rng)
    poly = vtk.vtkPolyData()
    vpoints = vtk.vtkPoints()
    vpoints.SetData(numpy_to_vtk(points, deep=True))
    poly.SetPoints(vpoints)
    delaunay = vtk.vtkDelaunay3D()
    delaunay.SetInputData(poly)
    delaunay.SetTolerance(1e-6)
    delaunay.Update()
    full = delaunay.GetOutput()
    cells = vtk_to_numpy(full.GetCells().GetConnectivityArray()).reshape(-1, 4)
    corners = vtk_to_numpy(full.GetPoints().GetData()).astype(np.float64)
    centroids = corners[cells].mean(axis=1)
    edge_a = corners[cells[:, 1]] - corners[cells[:, 0]]
    edge_b = corners[cells[:, 2]] - corners[cells[:, 0]]
    edge_c = corners[cells[:, 3]] - corners[cells[:, 0]]
    volume = np.einsum("ij,ij->i", np.cross(edge_a, edge_b), edge_c) / 6
    keep = (bore_distance(centroids[:, :2]) > 0) & (np.abs(volume) > 1e-12)
    cells = cells[keep]
    used, remapped = np.unique(cells, return_inverse=True)
    cells = remapped.reshape(-1, 4)
    corners = corners[used]

    grid = vtk.vtkUnstructuredGrid()
    gpoints = vtk.vtkPoints()
    gpoints.SetData(numpy_to_vtk(corners, deep=True))
    grid.SetPoints(gpoints)
    offsets = numpy_to_vtkIdTypeArray(np.arange(0, 4 * len(cells) + 1, 4, dtype=np.int64), deep=True)
    connectivity = numpy_to_vtkIdTypeArray(cells.reshape(-1).astype(np.int64), deep=True)
    cell_array = vtk.vtkCellArray()
    cell_array.SetData(offsets, connectivity)
    grid.SetCells(vtk.VTK_TETRA, cell_array)
    scalars = numpy_to_vtk(blobs_field(corners), deep=True)
    scalars.SetName("blobs")
    grid.GetPointData().SetScalars(scalars)
    pairs = [(0, 1), (0, 2), (0, 3), (1, 2), (1, 3), (2, 3)]
    mean_edge = np.mean([np.linalg.norm(corners[cells[:, i]] - corners[cells[:, j]], axis=1).mean()
                         for i, j in pairs])
    return grid, float(mean_edge)


def write_vtu(grid, path):
    writer = vtk.vtkXMLUnstructuredGridWriter()
    writer.SetFileName(path)
    writer.SetInputData(grid)
    writer.SetDataModeToAppended()
    writer.EncodeAppendedDataOff()
    if not writer.Write():
        raise RuntimeError(f"{path}: vtkXMLUnstructuredGridWriter could not write the mesh")


def vtk_opacity_points(matched):
    """Opacity control points for VTK; matched: -ln(1 - a) at dense points, VTK's attenuation."""
    if not matched:
        return OPACITY
    xs = np.linspace(0, 1, 65)
    a = np.interp(xs, [p[0] for p in OPACITY], [p[1] for p in OPACITY])
    return [[float(x), float(-math.log(1 - v))] for x, v in zip(xs, a)]


def volume_property(scalar_range, unit_distance, matched):
    lo, hi = scalar_range
    opacity_points = vtk_opacity_points(matched)
    colors = vtk.vtkColorTransferFunction()
    colors.SetColorSpaceToRGB()
    # VTK 9.1's linear ray integrator (and the pre-integration tables built from it) collects
    # only the first opacity control point, so it interpolates opacity linearly between the
    # colour control points alone. Colour points at every opacity abscissa, on the same colour
    # ramp, leave the colour function unchanged and give the integrator every opacity point.
    xs = sorted({p[0] for p in COLORS} | {p[0] for p in opacity_points})
    for x in xs:
        colors.AddRGBPoint(lo + x * (hi - lo), *[float(np.interp(x, [p[0] for p in COLORS], [p[k] for p in COLORS]))
                                                 for k in (1, 2, 3)])
    opacity = vtk.vtkPiecewiseFunction()
    for x, a in opacity_points:
        opacity.AddPoint(lo + x * (hi - lo), a)
    prop = vtk.vtkVolumeProperty()
    prop.SetColor(colors)
    prop.SetScalarOpacity(opacity)
    prop.SetScalarOpacityUnitDistance(unit_distance)
    prop.SetInterpolationTypeToLinear()
    prop.ShadeOff()
    return prop


def make_mapper(kind, integrator):
    if kind == "bunyk":
        mapper = vtk.vtkUnstructuredGridVolumeRayCastMapper()
    elif kind == "zsweep":
        mapper = vtk.vtkUnstructuredGridVolumeZSweepMapper()
    elif kind == "projected_tetrahedra":
        return vtk.vtkProjectedTetrahedraMapper()
    else:
        raise ValueError(f"unknown VTK mapper '{kind}'")
    # A fixed full-resolution image: no frame-rate driven coarsening between frames.
    mapper.SetAutoAdjustSampleDistances(0)
    mapper.SetImageSampleDistance(1.0)
    if integrator == "linear":
        mapper.SetRayIntegrator(vtk.vtkUnstructuredGridLinearRayIntegrator())
    return mapper


class VtkScene:
    """One render window showing one volume; frames come back as float RGB, rows top to bottom."""

    def __init__(self, grid, kind, integrator, prop, size):
        self.window = vtk.vtkRenderWindow()
        self.window.SetOffScreenRendering(1)
        self.window.SetMultiSamples(0)
        self.window.SetAlphaBitPlanes(0)
        self.window.SetSize(size, size)
        self.renderer = vtk.vtkRenderer()
        self.renderer.SetBackground(0, 0, 0)
        self.renderer.SetUseFXAA(False)
        self.window.AddRenderer(self.renderer)
        self.mapper = make_mapper(kind, integrator)
        self.mapper.SetInputData(grid)
        self.volume = vtk.vtkVolume()
        self.volume.SetMapper(self.mapper)
        self.volume.SetProperty(prop)
        self.renderer.AddVolume(self.volume)
        self.set_camera(CAMERA)

    def set_camera(self, cam):
        camera = self.renderer.GetActiveCamera()
        camera.SetPosition(*cam["position"])
        camera.SetFocalPoint(*cam["focal_point"])
        camera.SetViewUp(*cam["up"])
        camera.SetViewAngle(cam["fov_deg"])
        camera.OrthogonalizeViewUp()
        self.renderer.ResetCameraClippingRange()

    def render(self):
        start = time.perf_counter()
        self.window.Render()
        return time.perf_counter() - start

    def image(self):
        grab = vtk.vtkWindowToImageFilter()
        grab.SetInput(self.window)
        grab.SetInputBufferTypeToRGB()
        grab.ReadFrontBufferOff()
        grab.Update()
        out = grab.GetOutput()
        w, h, _ = out.GetDimensions()
        pixels = vtk_to_numpy(out.GetPointData().GetScalars()).reshape(h, w, 3)
        return pixels[::-1].astype(np.float64) / 255.0  # VTK's rows run bottom to top


def orbit_cameras(frames):
    """Views around the focal point about the up axis, starting at CAMERA."""
    focal = np.array(CAMERA["focal_point"], dtype=float)
    offset = np.array(CAMERA["position"], dtype=float) - focal
    views = []
    for i in range(frames):
        angle = 2 * math.pi * i / frames
        c, s = math.cos(angle), math.sin(angle)
        rotated = np.array([c * offset[0] + s * offset[2], offset[1], -s * offset[0] + c * offset[2]])
        views.append(dict(CAMERA, position=(focal + rotated).tolist()))
    return views


def facetray_scene(vtu_path, scalar_range, unit_distance, step, size):
    return {
        "data": {"path": os.path.abspath(vtu_path), "field": "blobs"},
        "camera": dict(CAMERA, projection="perspective"),
        "transfer_function": {"range": list(scalar_range), "colors": COLORS, "opacity": OPACITY,
                              "unit_distance": unit_distance},
        "render": {"size": [size, size], "background": [0, 0, 0], "sampling": "linear", "step": step},
    }


def read_png(path):
    reader = vtk.vtkPNGReader()
    reader.SetFileName(path)
    reader.Update()
    out = reader.GetOutput()
    w, h, _ = out.GetDimensions()
    components = out.GetPointData().GetScalars().GetNumberOfComponents()
    pixels = vtk_to_numpy(out.GetPointData().GetScalars()).reshape(h, w, components)
    return pixels[::-1, :, :3].astype(np.float64) / 255.0  # vtkPNGReader flips rows bottom to top


def write_png(rgb, path):
    data = np.ascontiguousarray((np.clip(rgb, 0, 1) * 255 + 0.5).astype(np.uint8)[::-1])
    image = vtk.vtkImageData()
    image.SetDimensions(data.shape[1], data.shape[0], 1)
    array = numpy_to_vtk(data.reshape(-1, 3), deep=True)
    image.GetPointData().SetScalars(array)
    writer = vtk.vtkPNGWriter()
    writer.SetFileName(path)
    writer.SetInputData(image)
    writer.Write()


def difference_stats(a, b):
    diff = np.abs(a - b)
    per_pixel = diff.max(axis=2)
    covered = (a.max(axis=2) > 0) | (b.max(axis=2) > 0)
    stats = {"mean_abs": float(diff.mean()), "max_abs": float(diff.max()),
             "mean_abs_covered": float(diff[covered].mean()) if covered.any() else 0.0,
             "covered_pixels": int(covered.sum())}
    for t in THRESHOLDS:
        stats[f"frac_over_{t}"] = float((per_pixel > t / 255 + 1e-9).mean())
    return stats, diff


def run_facetray(facetray, args_list):
    result = subprocess.run([facetray] + args_list, capture_output=True, text=True)
    if result.returncode != 0:
        raise RuntimeError(f"facetray {' '.join(args_list)} failed: {result.stderr.strip()}")
    return result.stdout


def load_average():
    return " ".join(f"{v:.2f}" for v in os.getloadavg())


def image_comparison(args, out):
    grid, mean_edge = make_mesh(args.image_tets, args.seed)
    vtu = os.path.join(out, "compare_tets_image.vtu")
    write_vtu(grid, vtu)
    scalar_range = grid.GetPointData().GetScalars().GetRange()
    unit_distance = 0.1
    step = mean_edge / 4
    scene = facetray_scene(vtu, scalar_range, unit_distance, step, args.size)
    scene_path = os.path.join(out, "compare_tets_image.json")
    with open(scene_path, "w") as f:
        json.dump(scene, f, indent=2)
    png = os.path.join(out, "facetray.png")
    start = time.perf_counter()
    run_facetray(args.facetray, ["render", scene_path, "-o", png])
    facetray_seconds = time.perf_counter() - start
    run_facetray(args.facetray, ["render", scene_path, "-o", os.path.join(out, "facetray.exr")])
    ours = read_png(png)

    report = {"mesh": {"tetrahedra": grid.GetNumberOfCells(), "points": grid.GetNumberOfPoints(),
                       "mean_edge": mean_edge, "scalar_range": list(scalar_range)},
              "step": step, "unit_distance": unit_distance, "size": args.size,
              "facetray_render_seconds": facetray_seconds, "comparisons": []}
    cases = [("bunyk", "linear", True), ("bunyk", "linear", False), ("bunyk", "default", True),
             ("zsweep", "linear", True), ("projected_tetrahedra", "default", True)]
    for kind, integrator, matched in cases:
        prop = volume_property(scalar_range, unit_distance, matched)
        scene_vtk = VtkScene(grid, kind, integrator, prop, args.size)
        scene_vtk.render()
        theirs = scene_vtk.image()
        name = f"vtk_{kind}_{integrator}_{'matched' if matched else 'as_given'}"
        write_png(theirs, os.path.join(out, name + ".png"))
        stats, diff = difference_stats(ours, theirs)
        write_png(np.clip(diff * 4, 0, 1), os.path.join(out, f"diff_x4_{name}.png"))
        stats.update(mapper=kind, integrator=integrator,
                     opacity="matched attenuation" if matched else "as given", image=name + ".png")
        report["comparisons"].append(stats)
        print(f"{name}: mean {stats['mean_abs']:.4f} max {stats['max_abs']:.4f} "
              + " ".join(f">{t}/255 {100 * stats[f'frac_over_{t}']:.2f}%" for t in THRESHOLDS), flush=True)
    return report


def timing(args, out):
    grid, mean_edge = make_mesh(args.timing_tets, args.seed)
    vtu = os.path.join(out, "compare_tets_timing.vtu")
    write_vtu(grid, vtu)
    scalar_range = grid.GetPointData().GetScalars().GetRange()
    unit_distance = 0.1
    size = args.timing_size
    report = {"mesh": {"tetrahedra": grid.GetNumberOfCells(), "points": grid.GetNumberOfPoints(),
                       "mean_edge": mean_edge}, "size": size, "frames": args.frames, "rows": []}
    views = orbit_cameras(args.frames)
    for kind, integrator in [("bunyk", "default"), ("bunyk", "linear"), ("zsweep", "default"),
                             ("projected_tetrahedra", "default")]:
        prop = volume_property(scalar_range, unit_distance, True)
        scene_vtk = VtkScene(grid, kind, integrator, prop, size)
        warmup = scene_vtk.render()
        times = []
        for view in views:
            scene_vtk.set_camera(view)
            times.append(scene_vtk.render())
        row = {"renderer": f"VTK {kind} ({integrator} integrator)" if kind != "projected_tetrahedra"
               else "VTK projected tetrahedra", "first_frame_s": warmup,
               "median_ms": 1000 * statistics.median(times), "load": load_average()}
        report["rows"].append(row)
        print(f"{row['renderer']}: median {row['median_ms']:.0f} ms (first {warmup:.2f} s), load {row['load']}",
              flush=True)
        del scene_vtk

    step = mean_edge / 4
    scene = facetray_scene(vtu, scalar_range, unit_distance, step, size)
    scene_path = os.path.join(out, "compare_tets_timing.json")
    with open(scene_path, "w") as f:
        json.dump(scene, f, indent=2)
    bench_json = os.path.join(out, "facetray_bench.json")
    load = load_average()
    run_facetray(args.facetray, ["bench", scene_path, "--frames", str(args.facetray_frames),
                                 "--warmup", "1", "--json", bench_json])
    with open(bench_json) as f:
        bench = json.load(f)
    report["facetray_bench"] = bench
    report["rows"].append({"renderer": "facetray linear (lavapipe)", "median_ms": bench_frame_ms(bench),
                           "load": load})
    print(f"facetray: median {bench_frame_ms(bench):.0f} ms, load {load}", flush=True)
    return report


def bench_frame_ms(bench):
    """The median frame time from `facetray bench --json`."""
    for key in ("frame_ms_median", "median_frame_ms"):
        if key in bench:
            return float(bench[key])
    frame = bench.get("frame_ms") or bench.get("frame")
    if isinstance(frame, dict):
        return float(frame.get("median", frame.get("mean")))
    if isinstance(frame, list):
        return float(statistics.median(frame))
    raise RuntimeError(f"facetray bench report has no frame time: keys {sorted(bench)}")


def markdown(results):
    lines = []
    img = results["image"]
    m = img["mesh"]
    lines.append(f"Image mesh: {m['tetrahedra']} tetrahedra, {m['points']} points, mean edge "
                 f"{m['mean_edge']:.4f}; facetray step {img['step']:.4f}, unit distance "
                 f"{img['unit_distance']}, {img['size']}x{img['size']}.")
    lines.append("")
    lines.append("| VTK mapper | integrator | VTK opacity | mean abs | max abs | > 2/255 | > 8/255 | > 32/255 |")
    lines.append("| --- | --- | --- | --- | --- | --- | --- | --- |")
    for c in img["comparisons"]:
        lines.append(f"| {c['mapper']} | {c['integrator']} | {c['opacity']} | {c['mean_abs']:.4f} | "
                     f"{c['max_abs']:.4f} | " + " | ".join(f"{100 * c[f'frac_over_{t}']:.2f}%"
                                                          for t in THRESHOLDS) + " |")
    if "timing" in results:
        t = results["timing"]
        lines.append("")
        lines.append(f"Timing mesh: {t['mesh']['tetrahedra']} tetrahedra, {t['size']}x{t['size']}, "
                     f"median over {t['frames']} orbit views after one warm-up frame.")
        lines.append("")
        lines.append("| renderer | median frame (ms) | load average (1, 5, 15 min) |")
        lines.append("| --- | --- | --- |")
        for row in t["rows"]:
            lines.append(f"| {row['renderer']} | {row['median_ms']:.0f} | {row['load']} |")
    return "\n".join(lines) + "\n"


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--out", required=True, help="output directory")
    parser.add_argument("--facetray", default=os.path.join(os.path.dirname(__file__), "..", "build", "facetray"))
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--size", type=int, default=512, help="image comparison size (square)")
    parser.add_argument("--image-tets", type=int, default=20000)
    parser.add_argument("--timing-tets", type=int, default=200000)
    parser.add_argument("--timing-size", type=int, default=512)
    parser.add_argument("--frames", type=int, default=5, help="VTK orbit views timed per mapper")
    parser.add_argument("--facetray-frames", type=int, default=3, help="facetray bench frames")
    parser.add_argument("--no-timing", action="store_true")
    args = parser.parse_args()
    os.makedirs(args.out, exist_ok=True)
    results = {"vtk_version": vtk.vtkVersion.GetVTKVersion(), "image": image_comparison(args, args.out)}
    if not args.no_timing:
        results["timing"] = timing(args, args.out)
    with open(os.path.join(args.out, "results.json"), "w") as f:
        json.dump(results, f, indent=2)
    table = markdown(results)
    with open(os.path.join(args.out, "results.md"), "w") as f:
        f.write(table)
    print(table)


if __name__ == "__main__":
    sys.exit(main())
