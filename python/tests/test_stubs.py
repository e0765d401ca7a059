"""The type stubs name every public function and class of the compiled module, and no others."""
import ast
import pathlib

import dancecut
from dancecut import _core


def test_stub_names_match_the_module():
    stub = pathlib.Path(_core.__file__).with_name("_core.pyi")
    if not stub.exists():  # the stub sits beside the module in the build tree and when installed
        stub = pathlib.Path(__file__).resolve().parents[1] / "dancecut" / "_core.pyi"
    tree = ast.parse(stub.read_text())
    names = set()
    for node in tree.body:
        if isinstance(node, (ast.FunctionDef, ast.ClassDef)):
            names.add(node.name)
        elif isinstance(node, ast.AnnAssign) and isinstance(node.target, ast.Name) and not node.target.id.startswith("_"):
            names.add(node.target.id)
    module = {n for n in dir(_core) if not n.startswith("__")}
    assert names == module
    motion_stub = next(n for n in tree.body if isinstance(n, ast.ClassDef) and n.name == "Motion")
    members = {n.name for n in motion_stub.body if isinstance(n, ast.FunctionDef)}
    assert members == {n for n in dir(dancecut.Motion) if not n.startswith("_")} | {"__len__"}


def test_public_api_has_docstrings():
    for name in dancecut.__all__:
        obj = getattr(dancecut, name)
        if callable(obj):
            assert obj.__doc__ and len(obj.__doc__) > 20, name
