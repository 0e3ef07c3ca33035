// Does not compile: line 4 names a variable that does not exist.
float broken(float x) {
  float y = x * 2.0;
  return y + not_declared;
}
