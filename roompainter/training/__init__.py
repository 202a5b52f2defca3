"""Training the demo model on procedural rooms: rooms.py (random rooms) -> materials.py (styles) -> data.py
(training views) -> train.py (VAE, UNet + ControlNet + text encoders)."""
