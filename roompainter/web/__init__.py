"""`roompainter serve`: a local web page per run folder (three.js, vendored in static/three)."""
