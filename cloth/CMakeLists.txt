# The cloth and secondary-motion stage arrives with its own issue.
