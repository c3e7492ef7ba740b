# SPDX-License-Identifier: Apache-2.0
# The type stubs (python/ghpf.pyi) describe the module that was built: same names, same keywords.
import ast
import inspect
import os
import pathlib
import re

import ghpf

STUB = pathlib.Path(os.environ.get("GHPF_STUB", pathlib.Path(ghpf.__file__).with_name("ghpf.pyi")))


def stub_tree():
    return ast.parse(STUB.read_text())


def test_stub_names_match_the_module():
    tree = stub_tree()
    stubbed = {n.name for n in tree.body if isinstance(n, (ast.FunctionDef, ast.ClassDef))}
    public = {n for n in dir(ghpf) if not n.startswith("_")}
    assert stubbed == public


def test_stub_functions_take_the_module_keywords():
    for node in stub_tree().body:
        if not isinstance(node, ast.FunctionDef):
            continue
        doc = getattr(ghpf, node.name).__doc__
        # pybind11 writes the signature as the first docstring line: name(a: T, b: T = d) -> R;
        # an overloaded function (a map's and a volume's form) lists each as "K. name(...)".
        lines = doc.splitlines()
        signatures = [lines[0]]
        if lines[0].startswith(node.name + "(*args, **kwargs)"):
            signatures = [l.split(". ", 1)[1] for l in lines if re.match(r"\d+\. " + node.name + r"\(", l)]
            assert signatures, node.name
        args = node.args
        stubbed = [a.arg for a in args.args + args.kwonlyargs]
        for signature in signatures:
            built = re.findall(r"(\w+): ", signature.split("(", 1)[1].rsplit(")", 1)[0])
            assert stubbed == built, node.name


def test_docstrings_say_units():
    for name in ["solve", "plan", "policy", "evaluate_path", "load_map", "trace", "astar",
                 "fast_marching", "fast_marching_path", "blur", "terrain_to_p", "draw_plan",
                 "risk_levels"]:
        assert "metre" in getattr(ghpf, name).__doc__ or "1/m" in getattr(ghpf, name).__doc__, name
    assert inspect.getdoc(ghpf.Map.extent)
