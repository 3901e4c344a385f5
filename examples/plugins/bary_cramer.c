/* Example barycentric plugin: Cramer's rule.
 *   polyaudit audit --plugin build/examples/libexample_bary.so:barycentric --test barycentric */
int barycentric(const double tri[6], double px, double py, double lambda[3]) {
  const double ax = tri[0], ay = tri[1], bx = tri[2], by = tri[3], cx = tri[4], cy = tri[5];
  const double abc = (bx - ax) * (cy - ay) - (by - ay) * (cx - ax);
  if (abc == 0) return 1;
  lambda[0] = ((bx - px) * (cy - py) - (by - py) * (cx - px)) / abc;
  lambda[1] = ((px - ax) * (cy - ay) - (py - ay) * (cx - ax)) / abc;
  lambda[2] = ((bx - ax) * (py - ay) - (by - ay) * (px - ax)) / abc;
  return 0;
}
