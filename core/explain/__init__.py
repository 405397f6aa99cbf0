"""Explaining a pixel: the ray tree behind it, recorded by the renderer's own arithmetic
(ray_tree), the board that writes it out, where things fall on the image (projection) and the
image split into the model's terms (term_views)."""
