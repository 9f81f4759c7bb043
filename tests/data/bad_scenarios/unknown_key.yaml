# expect: payload.colour 4
payload:
  mass: 1.0
  colour: red
