a: 1.5
b: ~
c: null
d:
e: [1, ~, 3]
f: {rows: 4, cols: 4, data: [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]}
g: [x, y]
h: true
i: .nan
j: -.inf
k: [[1, 2], {a: ~}]
