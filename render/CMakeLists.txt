# The render stage arrives with its own issue.
