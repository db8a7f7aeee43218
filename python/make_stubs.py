"""Type stubs for the buoyscope extension module with mypy's stubgen (Debian's mypy package):
  python3 python/make_stubs.py MODULE_DIR OUT.pyi
imports `buoyscope` from MODULE_DIR (the folder of buoyscope*.so, e.g. build/python) and writes its
stub. Run by setup.py when mypy is there; tests/script/check_pip_install.py checks the stub against
the module's names.

stubgen's pybind11 support (mypy 1.0's stubgenc) is used as it is, with three corrections for
this module's docstrings:
  - a signature is read from the docstring's first line only (pybind11's `name(arg: type, ...) ->
    type`; for an overloaded function its numbered lines); the module's own docstrings repeat a
    readable `name(arg=default) -> list of str` line below it, which stubgen would otherwise turn
    into a second, untyped overload with invalid types;
  - a property's type comes from its getter's pybind11 signature, not from prose such as "True:
    the runs drawn share one scene" (stubgen would take `True` for the type);
  - static methods (Scenario.from_toml) get @staticmethod and no `self`;
  - pybind11's `numpy.ndarray[numpy.float64]` (the dtype only) is written as numpy.typing's
    `NDArray[numpy.float64]` (numpy's ndarray takes a shape and a dtype).
Exit status 0 with the stub written, 3 when this mypy lacks that API (no stub), 1 on an error."""
import importlib
import os
import re
import sys

if len(sys.argv) != 3:
    sys.exit(__doc__)
module_dir, out = os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2])
try:
    from mypy import stubgenc
    from mypy.stubdoc import infer_sig_from_docstring
    needed = ("generate_stub_for_c_module", "generate_c_function_stub", "SignatureGenerator",
              "FallbackSignatureGenerator", "infer_prop_type_from_docstring")
    if not all(hasattr(stubgenc, n) for n in needed):
        raise ImportError("mypy.stubgenc without the mypy 1.0 API")
except ImportError as e:
    print(f"make_stubs: no stubs ({e})", file=sys.stderr)
    sys.exit(3)

sys.path.insert(0, module_dir)
module = importlib.import_module("buoyscope")
if not getattr(module, "__file__", "").startswith(module_dir + os.sep):
    sys.exit(f"make_stubs: imported buoyscope from {module.__file__}, not from {module_dir}")


def signature_lines(doc, name):
    """pybind11's signature lines of a docstring: the first, or the overloads' numbered ones."""
    lines = (doc or "").splitlines()
    if len(lines) > 1 and lines[1].strip() == "Overloaded function.":
        pat = re.compile(r"^\d+\. (" + re.escape(name) + r"\(.*)$")
        return [m.group(1) for m in map(pat.match, lines) if m]
    return lines[:1]


class FirstLineSignatures(stubgenc.SignatureGenerator):
    def get_function_sig(self, func, module_name, name):
        lines = signature_lines(getattr(func, "__doc__", None), name)
        return infer_sig_from_docstring("\n".join(lines), name) if lines else None

    def get_method_sig(self, func, module_name, class_name, name, self_var):
        return self.get_function_sig(func, module_name, name)


# Properties: no type from the prose of their docstrings (the getter's signature gives it).
stubgenc.infer_prop_type_from_docstring = lambda docstr: None

original_function_stub = stubgenc.generate_c_function_stub


def function_stub(module, name, obj, output, imports, sig_generators, self_var=None,
                  class_name=None):
    cls = getattr(module, class_name, None) if class_name else None
    if cls is not None and isinstance(vars(cls).get(name), staticmethod):
        lines = []
        original_function_stub(module, name, vars(cls)[name].__func__, lines, imports,
                               sig_generators)
        for line in lines:
            if line.startswith("def "):
                output.append("@staticmethod")
            output.append(line)
        return
    original_function_stub(module, name, obj, output, imports, sig_generators, self_var,
                           class_name)


stubgenc.generate_c_function_stub = function_stub
os.makedirs(os.path.dirname(out) or ".", exist_ok=True)
stubgenc.generate_stub_for_c_module(
    "buoyscope", out, [FirstLineSignatures(), stubgenc.FallbackSignatureGenerator()])
with open(out) as f:
    text = f.read()
text, arrays = re.subn(r"\bnumpy\.ndarray\[", "numpy.typing.NDArray[", text)
if arrays:
    text = re.sub(r"^import numpy$", "import numpy\nimport numpy.typing", text, count=1,
                  flags=re.M)
header = ("# Type stubs of the buoyscope extension module, made by python/make_stubs.py with "
          "mypy's stubgen\n# from the module's pybind11 signatures at build time.\n")
with open(out, "w") as f:
    f.write(header + text)
print(f"make_stubs: wrote {out}")
