"""The ground floor every layer stands on: exact arithmetic (the same bits on every CPU), bounded file reads,
the config schema's number types and error wording, and the command line's argument types."""
