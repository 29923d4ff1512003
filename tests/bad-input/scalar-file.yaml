# expect: must be a mapping
hello
