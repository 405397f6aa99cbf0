"""numba's cached code loaded without numba's refresh first (core/numba_loads.py): the same
image as a load after the refresh, and a function compiled afterwards in the same process
still finds every registry it needs."""
import subprocess
import sys

import numpy as np
from numba.core import caching

from rayscope.core.render import renderer as R
from rayscope.core.scene.lecture import LECTURE_TEXT
from rayscope.core.scene.reader import read_scene

FRESH = """
import numpy as np
from numba import njit, typed
from rayscope.core.render import renderer as R
from rayscope.core.scene.lecture import LECTURE_TEXT
from rayscope.core.scene.reader import read_scene
image = R.render(read_scene(LECTURE_TEXT).scene.with_density(40)).image

@njit
def later(a):                         # typed containers, sets, sorting, numpy: registries refresh() installs
    d = typed.Dict()
    d[1] = 2.0
    return np.sqrt(np.sum(a * 2.0)) + len({1, 2}) + sorted([3, 1])[0] + d[1]

print(later(np.ones(2)), int(image.astype(np.int64).sum()), image.tobytes().hex()[:64])
"""


def test_a_fresh_process_loads_the_kernel_quickly_and_still_compiles_afterwards():
    assert getattr(caching.Cache.load_overload, "quick", False)       # renderer installed it
    out = subprocess.run([sys.executable, "-c", FRESH], capture_output=True, text=True, check=True).stdout.split()
    image = R.render(read_scene(LECTURE_TEXT).scene.with_density(40)).image
    assert out == ["7.0", str(int(image.astype(np.int64).sum())), image.tobytes().hex()[:64]]
