"""The teaching tools over the pipeline: the lesson (a lecture as steps of the window), sweeps of a
parameter, and the exercises in which students write the lecture's formulas."""
