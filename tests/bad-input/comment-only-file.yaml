# expect: must be a mapping
# nothing here
