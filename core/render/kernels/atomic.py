"""Atomics for threads that share out rows as they go, and for the flag that stops them (numba has
no atomics on the CPU)."""
from numba.core import cgutils, types
from numba.extending import intrinsic


@intrinsic
def fetch_add(typingctx, counter):
    """counter[0] += 1 as one atomic step; returns the value before. counter: int64[:]."""
    def codegen(context, builder, signature, args):
        array = context.make_array(counter)(context, builder, value=args[0])
        place = cgutils.get_item_pointer(context, builder, counter, array, [context.get_constant(types.intp, 0)])
        # monotonic: only the count itself must be shared; the rows' pixels are published by
        # the end of the parallel region
        return builder.atomic_rmw("add", place, context.get_constant(types.int64, 1), "monotonic")
    return types.int64(counter), codegen


@intrinsic
def load_flag(typingctx, flag):
    """flag[0], read from memory each time. A plain read of an array that the loop does not write
    is loop-invariant to LLVM, which then reads it once before the loop: render_rows never saw a
    stop that another thread set during the pass. flag: int64[:]."""
    def codegen(context, builder, signature, args):
        array = context.make_array(flag)(context, builder, value=args[0])
        place = cgutils.get_item_pointer(context, builder, flag, array, [context.get_constant(types.intp, 0)])
        return builder.load_atomic(place, "acquire", 8)
    return types.int64(flag), codegen
