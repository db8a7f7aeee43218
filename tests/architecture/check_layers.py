"""The include rule of docs/architecture.md, checked over the source tree: a file in engine/LAYER
includes only headers of LAYER itself and of the layers below it (the table here mirrors the
CMake link graph), no engine file includes a header of app/, and the explorer's GL-free session
files include no GL, GLFW, ImGui, render or capture header; and the tests' one naming scheme (a
test file NAME_test.cpp beside the others of its layer; fuzz targets NAME_fuzz.cpp). Run with
--self-test it also shows
that it fails: it copies engine/ into a temporary tree, adds one upward include (physics ->
run) and expects the check to report it.
    check_layers.py SOURCE_DIR [--self-test]"""
import os
import re
import shutil
import sys
import tempfile

# Layer -> the layers its files may include (besides its own). Keep in step with
# engine/CMakeLists.txt and the picture in docs/architecture.md.
BELOW = {
    "core": set(),
    "scene": {"core"},
    "geometry": {"core", "scene"},
    "physics": {"core", "scene", "geometry"},
    "hydrodb": {"core"},
    "hydro": {"core", "scene", "geometry", "physics", "hydrodb"},
    "bim": {"core", "scene", "geometry", "physics", "hydrodb", "hydro"},
    "studies": {"core", "scene", "geometry", "physics", "hydrodb", "hydro", "bim"},
    "run": {"core", "scene", "geometry", "physics", "hydrodb", "hydro", "bim"},
    "sweep": {"core", "scene", "geometry", "physics", "hydrodb", "hydro", "bim", "run"},
    "render": {"core", "scene"},
    "capture": {"core", "scene", "geometry", "physics", "hydrodb", "hydro", "bim", "render"},
    "session": {"core", "scene", "geometry", "physics", "hydrodb", "hydro", "bim", "run"},
    "explorer": {"core", "scene", "geometry", "physics", "hydrodb", "hydro", "bim", "run", "sweep",
                 "render", "capture", "session"},
    "script": {"core", "scene", "geometry", "physics", "hydrodb", "hydro", "bim", "run", "sweep",
               "render", "capture", "session", "explorer", "studies"},
}
GL_HEADERS = re.compile(r'#include\s*[<"](GL/|GLFW/|imgui|glad|EGL/|render/|capture/)')
INCLUDE = re.compile(r'^\s*#\s*include\s*"([^"]+)"', re.M)


def check(src):
    engine = os.path.join(src, "engine")
    app_headers = {f for f in os.listdir(os.path.join(src, "app")) if f.endswith(".hpp")}
    problems = []
    for layer in sorted(os.listdir(engine)):
        d = os.path.join(engine, layer)
        if not os.path.isdir(d):
            continue
        if layer not in BELOW:
            problems.append(f"engine/{layer}: a layer the include rule does not know (add it to {__file__})")
            continue
        for name in sorted(os.listdir(d)):
            if not name.endswith((".cpp", ".hpp", ".h")):
                continue
            path = os.path.join(d, name)
            text = open(path, encoding="utf-8", errors="replace").read()
            rel = f"engine/{layer}/{name}"
            for inc in INCLUDE.findall(text):
                top = inc.split("/")[0] if "/" in inc else None
                if top is None:
                    if inc in app_headers:
                        problems.append(f"{rel}: includes the app's {inc}")
                    continue
                if top != layer and top in BELOW and top not in BELOW[layer]:
                    problems.append(f"{rel}: includes {inc} ({top} is not below {layer})")
            if layer == "session":  # the explorer's GL-free core
                for m in GL_HEADERS.finditer(text):
                    problems.append(f"{rel}: the GL-free session includes {m.group(0)}")
    return problems


# C++ files under tests/ that are not tests of their own (helpers, programs, fuzz harness parts).
NOT_TESTS = {"fuzz/make_seeds.cpp", "fuzz/replay_main.cpp", "cli/toy_model/toy_model.cpp",
             "bim/validate/validate_bim.cpp"}


def check_test_names(src):
    tests = os.path.join(src, "tests")
    problems = []
    for root, _, files in os.walk(tests):
        for name in sorted(files):
            rel = os.path.relpath(os.path.join(root, name), tests)
            if not name.endswith(".cpp") or rel in NOT_TESTS:
                continue
            want = "_fuzz.cpp" if rel.startswith("fuzz/") else "_test.cpp"
            if not name.endswith(want):
                problems.append(f"tests/{rel}: test files are named NAME{want}")
    return problems


def main():
    src = sys.argv[1]
    problems = check(src)
    for p in problems:
        print("upward include:", p)
    names = check_test_names(src)
    for p in names:
        print("test name:", p)
    problems += names
    ok = not problems
    if "--self-test" in sys.argv:
        tmp = tempfile.mkdtemp()
        try:
            shutil.copytree(os.path.join(src, "engine"), os.path.join(tmp, "engine"))
            shutil.copytree(os.path.join(src, "app"), os.path.join(tmp, "app"))
            victim = os.path.join(tmp, "engine", "physics", "model.hpp")
            with open(victim, "a") as f:
                f.write('\n#include "run/run.hpp"\n')
            caught = check(tmp)
            if not any("engine/physics/model.hpp: includes run/run.hpp" in p for p in caught):
                print("self-test: an added upward include (physics -> run) was not reported")
                ok = False
            else:
                print("self-test: an added upward include is reported:", caught[0])
        finally:
            shutil.rmtree(tmp)
    print("1 passed, 0 failed" if ok else "0 passed, 1 failed")
    sys.exit(0 if ok else 1)


main()
