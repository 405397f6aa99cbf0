"""The words of the scene language, each tied to the model field it sets.

One table serves the reader, the writer and the GUI's parameter paths.
"""
STATEMENTS = ("camera", "light_ambient", "light_source", "sphere", "background", "global_settings")

# field keyword -> (model attribute, kind); kind is "vector", "number" or "integer"
CAMERA_FIELDS = {
    "location": ("location", "vector"),
    "screen_size": ("screen_size", "number"),
    "density": ("density", "integer"),
}
FINISH_FIELDS = {
    "ambient": ("ka", "number"),
    "diffuse": ("kd", "number"),
    "specular": ("ks", "number"),
    "phong_size": ("n", "number"),
    "transparent": ("kt", "number"),
    "index": ("eta", "number"),
    "reflection": ("kr", "number"),
}
GLOBAL_FIELDS = {
    "max_trace_level": ("max_trace_level", "integer"),
    "adc_bailout": ("adc_bailout", "number"),
}
SPHERE_PARTS = ("color", "finish")

MAX_DENSITY = 16384
