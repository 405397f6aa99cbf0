"""The lab: tools that measure the product. `oracle` (the arbitrary-precision reference),
`accuracy_charts` (`rayscope accuracy`), `bench` and `bench_report` (`rayscope bench`),
`bench_inspect` (the inspector's time per pixel), `machine` (the machine a figure was taken on),
`output` (the folder a lab command writes, checked before any work).

What imports the lab: core/cli.py (the `accuracy` and `bench` commands), the window's speed
against accuracy tab (app/widgets/tradeoff.py: `bench.scene_sweep` and `bench_report.ERROR_FLOOR`)
and the window's own benchmark (app/lab/bench_gui.py: `machine`). Nothing below it imports it:
core/scene, core/render and core/explain stay free of it (the layers contract in pyproject.toml),
and within the lab no two modules import each other (tests/test_bench.py)."""
