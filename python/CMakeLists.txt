# The Python module is added by the Python issue; nothing here yet.
