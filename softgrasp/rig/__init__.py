"""The test rig, simulated (Sections 3.2, 3.3 and 4.3)."""
