"""Borrowed array views: the same data, shape and strides, without the reference count.

numba takes and drops a reference (an atomic add, a full memory barrier) each time an array
is bound to a new name, and inlining trace_sample binds every array it gets, per sample:
about 60 ns a sample on the two threads. A view whose meminfo is null skips all of that.
Only for arrays that outlive the view: the caller's arguments, and its own locals if it
holds them with keep_alive() past the views' last use: numba frees a local array right after
the last line that names it, and malloc then writes its free list into the first bytes, or
hands the memory to the next array allocated.
"""
from numba.core import cgutils, types
from numba.extending import intrinsic


@intrinsic
def borrowed(typingctx, arr):
    def codegen(context, builder, signature, args):
        src = context.make_array(arr)(context, builder, value=args[0])
        view = context.make_array(arr)(context, builder)
        for field in ("nitems", "itemsize", "data", "shape", "strides"):
            setattr(view, field, getattr(src, field))
        view.meminfo = cgutils.get_null_value(view.meminfo.type)
        view.parent = cgutils.get_null_value(view.parent.type)
        return view._getvalue()
    return arr(arr), codegen


@intrinsic
def keep_alive(typingctx, owners):
    """Does nothing, but names the arrays in the tuple `owners`: they live until this line."""
    def codegen(context, builder, signature, args):
        return context.get_dummy_value()
    return types.none(owners), codegen
