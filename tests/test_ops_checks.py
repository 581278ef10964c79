"""clothwild.ops.checks.check_mesh: the mesh check that meshing, smoothing, rasterising and
the distance queries share."""

import numpy as np
import pytest

from clothwild.ops.checks import check_mesh

TRI_V = np.array([[0.0, 0, 0], [1, 0, 0], [0, 1, 0]], np.float32)
TRI_F = np.array([[0, 1, 2]], np.int32)


def test_a_good_mesh_comes_back_as_float64_and_int64_with_its_values():
    v, f = check_mesh(TRI_V, TRI_F)
    assert v.dtype == np.float64 and f.dtype == np.int64
    np.testing.assert_array_equal(v, TRI_V)
    np.testing.assert_array_equal(f, TRI_F)
    v64, f64 = TRI_V.astype(np.float64), TRI_F.astype(np.int64)
    out = check_mesh(v64, f64)
    assert out[0] is v64 and out[1] is f64  # no copy where none is needed


def test_empty_arrays_are_an_empty_mesh_unless_faces_are_needed():
    v, f = check_mesh(np.zeros(0), [])
    assert v.shape == (0, 3) and f.shape == (0, 3)
    with pytest.raises(ValueError, match="faces: expected at least one face, got none"):
        check_mesh(TRI_V, np.zeros((0, 3), np.int64), min_faces=1)
    with pytest.raises(ValueError, match="faces: expected at least 2 faces, got 1"):
        check_mesh(TRI_V, TRI_F, min_faces=2)


@pytest.mark.parametrize(("verts", "faces", "message"), [
    (TRI_V[:, :2], TRI_F, r"verts: expected shape \(V, 3\), got \(3, 2\)"),
    (TRI_V, TRI_F[0], r"faces: expected shape \(F, 3\), got \(3,\)"),
    (TRI_V, TRI_F.astype(np.float32), "faces: expected integer indices, got dtype float32"),
    (TRI_V, [[0, 1, 3]], r"faces: expected indices in \[0, 3\), got \[0, 3\]"),
    (TRI_V, [[0, -1, 2]], r"faces: expected indices in \[0, 3\), got \[-1, 2\]"),
    (TRI_V.astype(np.complex64), TRI_F, "verts: expected real numbers, got dtype complex64"),
    (TRI_V.astype(object), TRI_F, "verts: expected real numbers, got dtype object"),
    (np.where(np.eye(3, dtype=bool), np.nan, TRI_V), TRI_F,
     "verts: expected finite coordinates, got NaN or inf"),
    (np.where(np.eye(3, dtype=bool), np.inf, TRI_V), TRI_F,
     "verts: expected finite coordinates, got NaN or inf"),
])
def test_what_no_mesh_operation_can_use_is_refused_by_name(verts, faces, message):
    with pytest.raises(ValueError, match=message):
        check_mesh(verts, faces)


def test_the_mesh_operations_refuse_non_finite_vertices():
    """Smoothing, mirroring, joining, rasterising and face normals passed NaN through
    before they shared the check; the distance queries refused it already."""
    from clothwild.recon.mesh import concat_meshes, laplacian_smooth, mirror_x
    from clothwild.render.raster import face_normals, merge_meshes

    bad = TRI_V.copy()
    bad[1, 0] = np.nan
    for call in (lambda: laplacian_smooth(bad, TRI_F), lambda: mirror_x(bad, TRI_F),
                 lambda: concat_meshes([(TRI_V, TRI_F), (bad, TRI_F)]),
                 lambda: face_normals(bad, TRI_F), lambda: merge_meshes([(bad, TRI_F)])):
        with pytest.raises(ValueError, match="verts: expected finite coordinates"):
            call()


def test_merge_close_vertices_refuses_digits_and_sizes_it_cannot_round():
    """digits=100 or coordinates near 1e300 overflowed the int64 rounding and merged every
    vertex into one (numpy warned only)."""
    from clothwild.recon.mesh import merge_close_vertices

    v = np.array([[0.0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]])
    f = np.array([[0, 1, 2], [0, 1, 3]])
    got_v, got_f = merge_close_vertices(v, f)
    assert len(got_v) == 4 and got_f.tolist() == f.tolist()
    for digits in (100, -1, "x", None, True):
        with pytest.raises(ValueError, match="digits: expected an integer from 0 to 12"):
            merge_close_vertices(v, f, digits)
    with pytest.raises(ValueError, match="cannot be rounded at 8 digits"):
        merge_close_vertices(v * 1e300, f)


def test_mesh_lists_and_settings_of_the_wrong_kind_are_named():
    """Ragged lists, items that are no (verts, faces) pair and a smoothing speed that is no
    number gave numpy's or Python's own errors."""
    from clothwild.recon.mesh import laplacian_smooth
    from clothwild.render.raster import merge_meshes

    with pytest.raises(ValueError, match="verts: expected an array .* rows of different"):
        check_mesh([[0, 0, 0], [1, 0]], TRI_F)
    for meshes, message in ((None, "meshes: expected a list"),
                            ([(TRI_V,)], r"meshes\[0\]: expected \(verts, faces\)"),
                            (["ab"], r"meshes\[0\]: expected"), ([3], r"meshes\[0\]")):
        with pytest.raises(ValueError, match=message):
            merge_meshes(meshes)
    for lamb in ("x", None, [0.5], True, float("nan")):
        with pytest.raises(ValueError, match="lamb: expected a finite number"):
            laplacian_smooth(TRI_V, TRI_F, lamb=lamb)
