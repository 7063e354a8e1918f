tank: {length: 0.8, width: 0.35
fluid: {depth: 0.25}
