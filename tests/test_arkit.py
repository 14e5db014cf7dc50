"""A ``.usdz`` that keeps ARKit's rules (Apple's AR Quick Look), checked rule by rule.

usd-core ships no ``usdchecker`` and no ``ComplianceChecker``, so the rules its ``--arkit`` mode applies
are checked here one at a time, as that checker states them: a zip package whose first file is its root
layer, a binary crate; only USD layers and PNG/JPEG images inside, nothing outside; Y up; only the prim
types ARKit renders; only UsdPreviewSurface shading, and every mesh bound to such a material.  On top of
them, every registered ``pxr.UsdValidation`` validator (the usdz package ones among them) reports no error.
"""

from __future__ import annotations

import zipfile

import pytest
from export_helpers import usd_errors
from helpers import ROOT

#: the prim types AR Quick Look renders (the ComplianceChecker's ARKitPrimTypeChecker), and typeless prims
ARKIT_PRIM_TYPES = {"", "Scope", "Xform", "Camera", "Shader", "Material", "Mesh", "Sphere", "Cube", "Cylinder",
                    "Cone", "Capsule", "GeomSubset", "Points", "SkelRoot", "Skeleton", "SkelAnimation",
                    "BlendShape", "SpatialAudio"}
ARKIT_SHADERS = {"UsdPreviewSurface", "UsdUVTexture", "UsdPrimvarReader_float", "UsdPrimvarReader_float2",
                 "UsdPrimvarReader_float3", "UsdPrimvarReader_float4", "UsdPrimvarReader_int",
                 "UsdTransform2d"}


@pytest.fixture(scope="module", params=[False, True], ids=["rigid", "skeleton"])
def package(request, tmp_path_factory):
    from luxogp.api import load_controller
    from luxogp.export import export, record_motions
    from luxogp.export.formats import ExportOptions

    motion = record_motions(load_controller(ROOT / "docs" / "results" / "hop_aimed_seed3.sexp"), [0.3])[0]
    path = tmp_path_factory.mktemp("usdz") / "lamp.usdz"
    export([motion], path, ExportOptions(up_axis="y", skeleton=request.param))
    return path


def test_the_package_is_a_zip_whose_first_file_is_a_binary_root_layer(package):
    with zipfile.ZipFile(package) as z:
        infos = z.infolist()
        assert infos[0].filename.endswith(".usdc") and z.read(infos[0].filename).startswith(b"PXR-USDC")
        assert all(i.compress_type == zipfile.ZIP_STORED for i in infos)  # usdz stores, never deflates
        assert all(i.filename.rsplit(".", 1)[-1] in {"usdc", "usda", "usd", "png", "jpg", "jpeg"} for i in infos)
        assert all(not i.filename.startswith(("/", "..")) and ".." not in i.filename.split("/") for i in infos)


def test_the_stage_keeps_arkits_rules(package):
    from pxr import Sdf, Usd, UsdGeom, UsdShade

    stage = Usd.Stage.Open(str(package))
    assert UsdGeom.GetStageUpAxis(stage) == UsdGeom.Tokens.y and UsdGeom.GetStageMetersPerUnit(stage) == 1.0
    assert stage.GetDefaultPrim() and stage.GetDefaultPrim().GetParent().IsPseudoRoot()
    prims = list(stage.Traverse())
    assert {p.GetTypeName() for p in prims} <= ARKIT_PRIM_TYPES
    shaders = [UsdShade.Shader(p) for p in prims if p.IsA(UsdShade.Shader)]
    assert shaders and {s.GetIdAttr().Get() for s in shaders} <= ARKIT_SHADERS
    meshes = [p for p in prims if p.IsA(UsdGeom.Mesh)]
    assert meshes
    for mesh in meshes:  # every mesh shaded by a UsdPreviewSurface material
        material, _ = UsdShade.MaterialBindingAPI(mesh).ComputeBoundMaterial()
        assert material, mesh.GetPath()
        surface = material.ComputeSurfaceSource()[0]
        assert surface and surface.GetIdAttr().Get() == "UsdPreviewSurface", mesh.GetPath()
    # everything it uses is inside the package: no layer or asset outside it
    for layer in stage.GetUsedLayers():
        assert layer.identifier.startswith(str(package)) or layer.anonymous, layer.identifier
    for prim in prims:
        for attr in prim.GetAttributes():
            if attr.GetTypeName() == Sdf.ValueTypeNames.Asset:
                assert not attr.Get(), f"{attr.GetPath()} points at an asset"
    assert usd_errors(stage) == []


def test_arkit_wants_y_up_which_is_an_option(tmp_path):
    # luxogp's world is Z up, and so is a default export; ARKit's rule asks for --up-axis y
    from pxr import Usd, UsdGeom

    from luxogp.api import load_controller
    from luxogp.export import export, record_motions

    motion = record_motions(load_controller(ROOT / "docs" / "results" / "hop_aimed_seed3.sexp"), [0.3])[0]
    export([motion], tmp_path / "z.usdz")
    assert UsdGeom.GetStageUpAxis(Usd.Stage.Open(str(tmp_path / "z.usdz"))) == UsdGeom.Tokens.z
