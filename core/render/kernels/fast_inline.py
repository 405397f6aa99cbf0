"""A faster copy of the IR that numba inlines: the first compile's largest cost, halved.

numba inlines a function marked inline="always" by copying its IR block by block, each block
with its own deep copy (copy.deepcopy) of the function's whole variable scope: blocks times
variables, for trace_sample's hundreds of blocks some 7 million Var copies, 60 % of the render
kernel's compile (cProfile, docs/performance.md "The first compile"). Here the blocks of one copy
share one memo, so that the scope is copied once, as the blocks shared it in the original. The
IR is the same (the tests compare the kernels' images bit for bit); only the Python objects that
hold it are fewer.

This leans on numba's internals (inline_closurecall's module-level `copy`, ir.Block's `scope`),
so pyproject.toml bounds numba above by the newest release it was tried with. Where another numba
lays them out otherwise, the fallback is numba's own plain inlining: install() changes nothing
when the layout differs or its self-check (one small IR copied, as the inliner copies it) fails,
and a copy that meets what it does not expect is made by copy.deepcopy itself. `ACTIVE` says
which of the two the kernels are compiled with.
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
        scope = getattr(x, "scope", None)
        if scope is None:                               # not the Block this was written for
            return _copy.deepcopy(x)
        if scope is not self._scope or id(x) in self._memo:
            self._scope, self._memo = scope, {}
        return _copy.deepcopy(x, self._memo)


def _self_check():
    """Whether the copier copies a small IR as numba's inliner needs it: the blocks of one copy
    share one new scope, each block's variables in it, the original untouched."""
    try:
        loc = _ir.Loc("fast_inline.py", 1)
        scope = _ir.Scope(None, loc)
        blocks = []
        for k in range(2):
            block = _ir.Block(scope, loc)
            block.append(_ir.Assign(_ir.Const(k, loc), scope.define(f"x{k}", loc), loc))
            blocks.append(block)
        copier = _BlockCopier()
        copies = [copier.deepcopy(b) for b in blocks]
        return (copies[0].scope is copies[1].scope is not scope
                and copies[1].body[0].target.scope is copies[0].scope
                and [b.body[0].target.name for b in copies] == ["x0", "x1"]
                and copier.deepcopy(blocks[0]).scope is not copies[0].scope)
    except Exception:                                  # (another numba's IR)
        return False


def install():
    """Have numba's inliner copy blocks through _BlockCopier (once); False, and numba's own
    inlining left as it is, where its layout is not the one this was written for."""
    if _inline is None or _ir is None or getattr(_inline, "copy", None) is not _copy:
        return isinstance(getattr(_inline, "copy", None), _BlockCopier)
    if not hasattr(_ir, "Block") or not _self_check():
        return False
    _inline.copy = _BlockCopier()
    return True


ACTIVE = install()
