"""Shared by every test: Qt's standard folders point at a test folder, so that no test writes
a recovery copy (or anything else) into the user's own application data."""
from PySide6.QtCore import QStandardPaths

QStandardPaths.setTestModeEnabled(True)
