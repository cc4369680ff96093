"""Flight domain, Python side: JSBSim wrapper, missions, features, expert pilots and traces,
and the registry entry (:mod:`pyrelrl.flight.spec`) that runs it on the one pipeline."""

import os

# JSBSim prints its banner on the first FGFDMExec unless this is set before jsbsim is imported.
os.environ.setdefault("JSBSIM_DEBUG", "0")
