// deprecated triangles= alias
polyhedron(points = [[0,0,0],[2,0,0],[0,2,0],[0,0,2]], triangles = [[0,1,2],[0,3,1],[0,2,3],[1,3,2]]);
