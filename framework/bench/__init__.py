"""`texgl bench`: run time against error (command.py) and the shipped scenes' frame times (scene_times.py)."""
