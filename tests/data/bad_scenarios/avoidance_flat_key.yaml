# expect: avoidance.influence 4
# The layout before law blocks: the message says where the key goes now.
avoidance:
  influence: 1.0
