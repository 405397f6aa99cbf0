"""The lab's tools: the arbitrary-precision oracle, the accuracy charts and the benchmarks.
They measure the product; no module of the product imports them."""
