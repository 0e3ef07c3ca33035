// int and uint parameters and results.
float affine(float x, int n, uint m) {
  return x * float(n) + float(m);
}

int difference(int a, int b) {
  return a - b;
}

uvec2 swapped(uvec2 v) {
  return v.yx;
}
