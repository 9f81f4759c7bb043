# expect: avoidance.gap.tangential 5
# vortex's key in the gap law's block: the message names the gap law and its keys.
avoidance:
  law: gap
  gap: {lookahead: 4.0, tangential: 1.0}
