"""Export: motion recording, USD and glTF writers keyed by suffix, previews."""
