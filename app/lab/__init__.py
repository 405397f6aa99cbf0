"""Tools that measure the window (`python -m rayscope.app.lab.bench_gui`); no product module imports them."""
