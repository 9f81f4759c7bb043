# expect: avoidance.gap.max_turn_deg 3
name: bad_turn
avoidance: {enabled: true, law: gap, gap: {max_turn_deg: 90}}
