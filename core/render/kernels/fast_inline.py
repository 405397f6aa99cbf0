"""A faster copy of the IR that numba inlines: the first compile's largest cost, halved.

numba inlines a function marked inline="always" by copying its IR block by block, each block
with its own deep copy (copy.deepcopy) of the function's whole variable scope: blocks times
variables, for trace_sample's hundreds of blocks some 7 million Var copies, 60 % of the render
kernel's compile (cProfile, docs/performance.md "The first compile"). Here the blocks of one copy
share one memo, so that the scope is copied once, as the blocks shared it in the original. The
IR is the same (the tests compare the kernels' images bit for bit); only the Python objects that
hold it are fewer. If numba's inliner is not laid out as expected (another numba), nothing is
changed.
"""
import copy as _copy

try:
    from numba.core import inline_closurecall as _inline, ir as _ir
except ImportError:                                  # (pragma: another numba)
    _inline = _ir = None


class _BlockCopier:
    """The `copy` module as numba's inliner sees it: deepcopy of an ir.Block, with no memo
    given, shares one memo with the blocks copied just before it from the same scope; a block
    met again (the next copy of the same IR) starts a new memo. Everything else is copy's."""

    def __init__(self):
        self._scope = None
        self._memo = None

    def __getattr__(self, name):
        return getattr(_copy, name)

    def deepcopy(self, x, memo=None, _nil=[]):
        if memo is not None or not isinstance(x, _ir.Block):
            return _copy.deepcopy(x, memo)
        if x.scope is not self._scope or id(x) in self._memo:
            self._scope, self._memo = x.scope, {}
        return _copy.deepcopy(x, self._memo)


def install():
    """Have numba's inliner copy blocks through _BlockCopier (once)."""
    if _inline is None or getattr(_inline, "copy", None) is not _copy:
        return False
    _inline.copy = _BlockCopier()
    return True


install()
