"""The scene as the language states it: immutable, nothing more than the text holds.

Names follow the lecture: O is a sphere's color, ka kd ks n kt eta kr its finish,
Ia the ambient light, Ip and P a light's color and position.
"""
from dataclasses import dataclass, field, replace

Vec = tuple  # (x, y, z) or (r, g, b), floats


@dataclass(frozen=True)
class Finish:
    ka: float = 0.1     # ambient
    kd: float = 0.6     # diffuse
    ks: float = 0.0     # specular
    n: float = 40.0     # phong_size
    kt: float = 0.0     # transparent
    eta: float = 1.0    # index
    kr: float = 0.0     # reflection


@dataclass(frozen=True)
class Sphere:
    center: Vec
    radius: float
    O: Vec = (1.0, 1.0, 1.0)
    finish: Finish = field(default_factory=Finish)


@dataclass(frozen=True)
class Light:
    P: Vec
    Ip: Vec


@dataclass(frozen=True)
class Camera:
    location: Vec = (0.0, 0.0, 80.0)
    screen_size: float = 60.0
    density: int = 300


@dataclass(frozen=True)
class Scene:
    camera: Camera = field(default_factory=Camera)
    Ia: Vec = (0.0, 0.0, 0.0)
    lights: tuple = ()
    spheres: tuple = ()
    background: Vec = (0.0, 0.0, 0.0)
    max_trace_level: int = 5
    adc_bailout: float = 1.0 / 255.0

    def with_density(self, density):
        return replace(self, camera=replace(self.camera, density=int(density)))
