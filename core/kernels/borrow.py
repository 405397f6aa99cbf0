"""Borrowed array views: the same data, shape and strides, without the reference count.

numba takes and drops a reference (an atomic add, a full memory barrier) each time an array
is bound to a new name, and inlining trace_sample binds every array it gets, per sample:
about 60 ns a sample on the two threads. A view whose meminfo is null skips all of that.
Only for arrays that outlive the view: the caller's arguments and its own locals.
"""
from numba.core import cgutils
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
