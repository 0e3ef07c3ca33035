g

void g(float x) { }
