name: [s
