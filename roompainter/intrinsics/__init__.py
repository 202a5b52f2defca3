"""PBR materials after stage 2: estimators of per-view albedo, roughness and metallic (estimators.py, net.py)
and their merge into each instance's atlas (bake.py)."""
