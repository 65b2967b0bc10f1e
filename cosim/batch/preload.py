"""Imported by the local backend's fork server: loads the heavy modules once, so that every worker
forked from it starts with them already imported (a fork in ~10 ms instead of seconds of imports).

Importing starts nothing: no SUMO simulation, no GL context, no threads (the thread caps are set).
"""

from .worker import preload, set_thread_env

set_thread_env()
preload()
