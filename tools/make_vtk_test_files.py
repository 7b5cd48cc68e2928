#!/usr/bin/python3
"""Write VTK unstructured-grid test files with VTK itself, plus what VTK says about them.

Usage: make_vtk_test_files.py OUTPUT_DIR [OPENFOAM_CASE_DIR]

One small mesh with every 3D cell type facetray reads (hexahedron, voxel, wedge, pyramid,
tetrahedron and two polyhedra) whose neighbouring cells share faces, with point and cell
arrays of several types, is written in every encoding ParaView and VTK produce: .vtu ascii,
inline binary (UInt32 and UInt64 headers, Int32 and Int64 ids, big-endian), appended raw and
base64, zlib-compressed in several blocks, several pieces; legacy .vtk ASCII and BINARY in the
5.1 (OFFSETS/CONNECTIVITY) and 4.2 layouts. expected.json records the counts, cell types,
per-cell volumes, face counts and array values as VTK computes them, for the tests to compare.

Given an OpenFOAM case, its internal mesh at the last time step is also converted by VTK's
OpenFOAM reader (polyhedra kept whole) into NAME.vtu (ParaView's default: appended raw,
zlib) and NAME.vtk (legacy binary), so that a real general-polyhedral mesh with non-planar
faces is read through both formats. Its domain must be a box (as hotRoomDual's room is):
its total volume is what the tests check the cell volumes against.
"""
import json
import os
import sys

import vtk
from vtk.util.numpy_support import vtk_to_numpy


def build_grid(point_type):
    pts = [
        (0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0), (0, 0, 1), (1, 0, 1), (1, 1, 1), (0, 1, 1),  # 0-7 cube A
        (2, 0, 0), (2, 1, 0), (2, 0, 1), (2, 1, 1),  # 8-11 cube B beyond x = 1
        (0.5, 0.5, 2.0),  # 12 pyramid apex above cube A
        (0.5, -1.0, 1.5),  # 13 tetrahedron tip in front of the pyramid
        (3, 0.5, 0), (3, 0.5, 1),  # 14-15 wedge ridge beyond x = 2
        (0, -1, 0), (1, -1, 0), (1, -1, 1), (0, -1, 1),  # 16-19 polyhedron cube below y = 0
        (0.5, -1.5, 0.5),  # 20 tip of the second polyhedron
    ]
    points = vtk.vtkPoints()
    points.SetDataType(point_type)
    for p in pts:
        points.InsertNextPoint(p)
    grid = vtk.vtkUnstructuredGrid()
    grid.SetPoints(points)

    def add(cell_type, ids):
        grid.InsertNextCell(cell_type, len(ids), ids)

    add(vtk.VTK_HEXAHEDRON, [0, 1, 2, 3, 4, 5, 6, 7])
    add(vtk.VTK_VOXEL, [1, 8, 2, 9, 5, 10, 6, 11])  # x, then y, then z
    add(vtk.VTK_PYRAMID, [4, 5, 6, 7, 12])
    add(vtk.VTK_TETRA, [4, 5, 12, 13])
    add(vtk.VTK_WEDGE, [8, 9, 14, 10, 11, 15])
    # A cube below cube A (shares its y = 0 face) whose bottom is split in two triangles
    # and whose faces are listed with mixed orientations, as files in the wild have them.
    cube_faces = [
        [0, 1, 5, 4],  # y = 0, shared with the hexahedron
        [16, 19, 18, 17],  # y = -1, shared with the second polyhedron
        [16, 0, 4, 19],  # x = 0
        [1, 17, 18, 5],  # x = 1, reversed
        [16, 17, 1],  # z = 0, two triangles
        [16, 1, 0],
        [19, 4, 5, 18],  # z = 1
    ]
    add_polyhedron(grid, cube_faces)
    # A square pyramid below it, as a polyhedron.
    add_polyhedron(grid, [[16, 17, 18, 19], [16, 20, 17], [17, 20, 18], [18, 20, 19], [19, 20, 16]])
    return grid


def add_polyhedron(grid, faces):
    stream = vtk.vtkIdList()
    stream.InsertNextId(len(faces))
    for face in faces:
        stream.InsertNextId(len(face))
        for v in face:
            stream.InsertNextId(v)
    grid.InsertNextCell(vtk.VTK_POLYHEDRON, stream)


def add_arrays(grid):
    n_points, n_cells = grid.GetNumberOfPoints(), grid.GetNumberOfCells()

    def array(kind, name, components, values):
        a = kind()
        a.SetName(name)
        a.SetNumberOfComponents(components)
        for v in values:
            a.InsertNextTuple(v if components > 1 else (v,))
        return a

    xyz = [grid.GetPoint(i) for i in range(n_points)]
    pd, cd = grid.GetPointData(), grid.GetCellData()
    pd.AddArray(array(vtk.vtkFloatArray, "pressure", 1, [x + 2 * y + 3 * z for x, y, z in xyz]))
    pd.AddArray(array(vtk.vtkDoubleArray, "velocity", 3, [(y, -x, 0.25 * z) for x, y, z in xyz]))
    pd.AddArray(array(vtk.vtkIntArray, "pointIndex", 1, range(n_points)))
    cd.AddArray(array(vtk.vtkDoubleArray, "temperature", 1, [300.0 + 1.5 * c for c in range(n_cells)]))
    cd.AddArray(array(vtk.vtkFloatArray, "flux", 3, [(c, 2 * c, -c) for c in range(n_cells)]))
    cd.AddArray(array(vtk.vtkLongLongArray, "cellId64", 1, [c * 1000003 for c in range(n_cells)]))
    # Active attributes: the legacy writer stores these as SCALARS (with LOOKUP_TABLE) and
    # VECTORS, the others as FIELD arrays.
    pd.SetActiveScalars("pressure")
    pd.SetActiveVectors("velocity")
    cd.SetActiveScalars("temperature")
    cd.SetActiveVectors("flux")


def cell_volumes(grid):
    sizes = vtk.vtkCellSizeFilter()
    sizes.SetInputData(grid)
    sizes.ComputeVertexCountOff()
    sizes.ComputeLengthOff()
    sizes.ComputeAreaOff()
    sizes.ComputeVolumeOn()
    sizes.Update()
    return [float(v) for v in vtk_to_numpy(sizes.GetOutput().GetCellData().GetArray("Volume"))]


def face_counts(grid):
    """Unique faces and faces shared by two cells, by vertex set, from VTK's cell faces."""
    users = {}
    per_cell = []
    for c in range(grid.GetNumberOfCells()):
        cell = grid.GetCell(c)
        per_cell.append(cell.GetNumberOfFaces())
        for f in range(cell.GetNumberOfFaces()):
            face = cell.GetFace(f)
            key = tuple(sorted(face.GetPointId(k) for k in range(face.GetNumberOfPoints())))
            users.setdefault(key, []).append(c)
    interior = sum(1 for cells in users.values() if len(cells) == 2)
    return per_cell, len(users), interior


def expected(grid, box_domain):
    """What VTK says about a grid. VTK's cell volumes are exact for the standard cells and the
    small convex polyhedra; for a real polyhedral mesh with concave cells (whose volumes VTK
    takes from a convex triangulation) only the total is recorded: the box's volume."""
    per_cell, faces, interior = face_counts(grid)
    arrays = []
    for location, data in (("point", grid.GetPointData()), ("cell", grid.GetCellData())):
        for i in range(data.GetNumberOfArrays()):
            a = data.GetArray(i)
            values = vtk_to_numpy(a).reshape(-1).astype(float)
            arrays.append({
                "name": a.GetName(),
                "location": location,
                "components": a.GetNumberOfComponents(),
                "count": int(values.size),
                "min": float(values.min()),
                "max": float(values.max()),
                "sum": float(values.sum()),
                "head": values[:200].tolist(),
            })
    x0, x1, y0, y1, z0, z1 = grid.GetBounds()
    return {
        "points": grid.GetNumberOfPoints(),
        "cells": grid.GetNumberOfCells(),
        "cell_types": [grid.GetCellType(c) for c in range(grid.GetNumberOfCells())],
        "faces_per_cell": per_cell,
        "faces": faces,
        "interior_faces": interior,
        "volumes": None if box_domain else cell_volumes(grid),
        "total_volume": (x1 - x0) * (y1 - y0) * (z1 - z0) if box_domain else sum(cell_volumes(grid)),
        "arrays": arrays,
    }


def write_xml(grid, path, mode, header="UInt32", ids="Int64", compress=False, big_endian=False,
              encode_appended=True, pieces=1, block_size=96):
    w = vtk.vtkXMLUnstructuredGridWriter()
    w.SetFileName(path)
    w.SetInputData(grid)
    {"ascii": w.SetDataModeToAscii, "binary": w.SetDataModeToBinary, "appended": w.SetDataModeToAppended}[mode]()
    w.SetEncodeAppendedData(encode_appended)
    w.SetHeaderTypeToUInt64() if header == "UInt64" else w.SetHeaderTypeToUInt32()
    w.SetIdTypeToInt64() if ids == "Int64" else w.SetIdTypeToInt32()
    if compress:
        w.SetCompressorTypeToZLib()
        if block_size:
            w.SetBlockSize(block_size)  # small blocks make every small array span several
    else:
        w.SetCompressorTypeToNone()
    w.SetByteOrderToBigEndian() if big_endian else w.SetByteOrderToLittleEndian()
    w.SetNumberOfPieces(pieces)
    if w.Write() != 1:
        raise RuntimeError("VTK could not write " + path)


def write_legacy(grid, path, binary, version):
    w = vtk.vtkUnstructuredGridWriter()
    w.SetFileName(path)
    w.SetInputData(grid)
    w.SetFileTypeToBinary() if binary else w.SetFileTypeToASCII()
    w.SetFileVersion(version)
    if w.Write() != 1:
        raise RuntimeError("VTK could not write " + path)


def read_back(path):
    """Reads a written file with VTK, so the expectations come from what VTK stored."""
    reader = vtk.vtkXMLUnstructuredGridReader() if path.endswith(".vtu") else vtk.vtkUnstructuredGridReader()
    reader.SetFileName(path)
    reader.Update()
    return reader.GetOutput()


def read_openfoam(case):
    """The internal mesh of an OpenFOAM case at its last time, with polyhedra kept whole."""
    name = os.path.basename(os.path.normpath(case))
    reader = vtk.vtkOpenFOAMReader()
    reader.SetFileName(os.path.join(case, "system", "controlDict"))
    reader.DecomposePolyhedraOff()
    reader.UpdateInformation()
    reader.DisableAllPatchArrays()
    reader.SetPatchArrayStatus("internalMesh", 1)
    times = reader.GetTimeValues()
    reader.UpdateTimeStep(times.GetValue(times.GetNumberOfTuples() - 1))
    return name, reader.GetOutput().GetBlock(0)


def main():
    if len(sys.argv) not in (2, 3):
        sys.exit("usage: make_vtk_test_files.py OUTPUT_DIR [OPENFOAM_CASE_DIR]")
    out = sys.argv[1]
    os.makedirs(out, exist_ok=True)
    files = {}
    for point_type, suffix in ((vtk.VTK_FLOAT, ""), (vtk.VTK_DOUBLE, "_double")):
        grid = build_grid(point_type)
        add_arrays(grid)
        variants = {
            "ascii": dict(mode="ascii"),
            "binary_uint32": dict(mode="binary", header="UInt32", ids="Int32"),
            "binary_uint64": dict(mode="binary", header="UInt64", ids="Int64"),
            "binary_zlib": dict(mode="binary", compress=True),
            "binary_bigendian": dict(mode="binary", big_endian=True),
            "appended_raw": dict(mode="appended", encode_appended=False),
            "appended_base64": dict(mode="appended", encode_appended=True, header="UInt64"),
            "appended_raw_zlib": dict(mode="appended", encode_appended=False, compress=True, header="UInt64"),
            "appended_base64_zlib": dict(mode="appended", encode_appended=True, compress=True, ids="Int32"),
            "pieces": dict(mode="binary", pieces=3),
        }
        for name, options in variants.items():
            files[name + suffix + ".vtu"] = lambda p, g=grid, o=options: write_xml(g, p, **o)
        for binary in (False, True):
            for version in (51, 42):
                name = "legacy_%s_%d%s.vtk" % ("binary" if binary else "ascii", version, suffix)
                files[name] = lambda p, g=grid, b=binary, v=version: write_legacy(g, p, b, v)

    openfoam_names = set()
    if len(sys.argv) == 3:
        name, grid = read_openfoam(sys.argv[2])
        openfoam_names.add(name)
        files[name + ".vtu"] = lambda p, g=grid: write_xml(g, p, mode="appended", encode_appended=False, compress=True,
                                                                  block_size=None)
        files[name + ".vtk"] = lambda p, g=grid: write_legacy(g, p, True, 51)

    record = {}
    for name, write in sorted(files.items()):
        path = os.path.join(out, name)
        write(path)
        record[name] = expected(read_back(path), box_domain=name.split(".")[0] in openfoam_names)
    with open(os.path.join(out, "expected.json"), "w") as f:
        json.dump(record, f, indent=1)


if __name__ == "__main__":
    main()
