"""The scene language (docs/scene-language.md): text to model (lexer, reader), model to text (writer,
edit), the name of every value (paths), the lecture's scene, the bundled examples and the export to
POV-Ray's language."""
