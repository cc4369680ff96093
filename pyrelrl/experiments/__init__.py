"""Running many trials: parallel sweeps with one Prolog engine per worker process."""
