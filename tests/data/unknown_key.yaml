tank: {length: 0.8, width: 0.35, height: 0.5}
fluid:
  depht: 0.25
