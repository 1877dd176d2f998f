# Only comments: no document at all.
# expect line 1: - | empty
