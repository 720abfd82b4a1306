name: [unclosed
module: 0.4
