"""The scene language (SPEC section 1): text to model (lexer, reader), model to text (writer,
edit), the lecture's scene, the bundled examples and the export to POV-Ray's language."""
