# expect: must be a mapping
- name: stage1
- name: stage2
