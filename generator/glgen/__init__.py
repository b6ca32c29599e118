"""glgen: parse the Khronos registry into one model, select a subset, emit sources.

The pipeline is parse -> model -> select -> emit. Every emitter (the GLEW-style
loader, the spyglass tracer) reads the same model, so there is one parser.
"""
