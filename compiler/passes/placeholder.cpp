// Placeholder so the library has a source while the passes are written; delete once passes/*.cpp exist.
