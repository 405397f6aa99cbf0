"""numba's inliner copies a function's IR through fast_inline's copier: the blocks of one copy
share one copy of their scope, and a second copy of the same IR is a new one."""
from numba.core import inline_closurecall, ir

from rayscope.core.render.kernels import fast_inline


def blocks():
    scope, loc = ir.Scope(None, ir.Loc("f.py", 1)), ir.Loc("f.py", 1)
    out = []
    for k in range(3):
        block = ir.Block(scope, loc)
        var = scope.define(f"x{k}", loc)
        block.append(ir.Assign(ir.Const(k, loc), var, loc))
        out.append(block)
    return out


def test_numbas_inliner_uses_the_copier():
    assert isinstance(inline_closurecall.copy, fast_inline._BlockCopier)
    assert inline_closurecall.copy.copy is __import__("copy").copy        # everything else is copy's


def test_the_blocks_of_one_copy_share_one_scope_and_a_second_copy_is_new():
    copier = fast_inline._BlockCopier()
    original = blocks()
    first = [copier.deepcopy(b) for b in original]
    assert len({id(b.scope) for b in first}) == 1 and first[0].scope is not original[0].scope
    assert [b.body[0].target.name for b in first] == ["x0", "x1", "x2"]
    assert first[1].body[0].target.scope is first[0].scope
    second = [copier.deepcopy(b) for b in original]
    assert not {id(b) for b in second} & {id(b) for b in first}
    assert second[0].scope is not first[0].scope


def test_where_numbas_layout_differs_the_inliner_is_left_plain(monkeypatch):
    """The fallback: another numba whose inliner has no module-level copy, or whose IR the
    self-check does not copy as expected, keeps numba's own inlining."""
    import copy
    assert fast_inline.ACTIVE and fast_inline._self_check()
    monkeypatch.setattr(inline_closurecall, "copy", copy)
    monkeypatch.setattr(fast_inline, "_self_check", lambda: False)
    assert fast_inline.install() is False and inline_closurecall.copy is copy
    monkeypatch.delattr(inline_closurecall, "copy")
    assert fast_inline.install() is False and not hasattr(inline_closurecall, "copy")


def test_a_block_without_a_scope_is_copied_plainly():
    class Odd(ir.Block):
        def __init__(self):
            self.body = [1, [2]]
    odd = Odd()
    copied = fast_inline._BlockCopier().deepcopy(odd)
    assert copied.body == [1, [2]] and copied.body[1] is not odd.body[1]
