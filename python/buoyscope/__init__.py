"""buoyscope as an installed package (`pip install --no-build-isolation .`, README "Python
package"): the compiled extension module buoyscope/buoyscope*.so, re-exported here so that
`import buoyscope` gives the same names as the build tree's module (PYTHONPATH=build/python), and
the shipped files in buoyscope/share/buoyscope/, which the module finds beside itself
(engine/core/resources.cpp; `buoyscope.data_dir()`)."""
from . import buoyscope as _extension

# Every name of the extension, its __doc__, __version__, __commit__ and __provenance__ included;
# not the names that make it a module of its own (this package keeps its own).
globals().update({k: v for k, v in vars(_extension).items()
                  if k not in ("__name__", "__file__", "__loader__", "__spec__", "__package__",
                               "__path__", "__builtins__", "__cached__")})
# The classes report themselves as buoyscope.X (as in the build tree's module), not
# buoyscope.buoyscope.X.
for _obj in list(globals().values()):
    if isinstance(_obj, type) and getattr(_obj, "__module__", "") == _extension.__name__:
        try:
            _obj.__module__ = __name__
        except (AttributeError, TypeError):
            pass
del _obj
