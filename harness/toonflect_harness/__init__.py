"""toonflect harness: renders FrameScripts (docs/framescript.md) on every runtime.

Executors (`exec_*.py`) run a FrameScript on one API; `planner.py` turns a scene into one;
`scene.py` reads the declarative scene format.
"""
