"""The Qt window: a thin view over rayscope.core (the window, the document, files, the render worker)."""
