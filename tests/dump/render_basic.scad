render() cube();
render(convexity = 4) { cube(); sphere(); }
render(2) cube();
render();
