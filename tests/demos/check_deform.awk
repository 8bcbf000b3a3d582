# Compares a deformed surface with the rest surface (same vertices, same order: both are
# `scadform deform` outputs, the rest one with the identity pose) handle by handle.
#   awk -f check_deform.awk -v radius=R -v tol=F HANDLES POSE REST.off POSED.off
# For each handle j with transform T_j (pose line: 3 numbers, a translation, or 12, [R|t]),
# the rest vertices v within `radius` of the handle must land near T_j v (within tol * D,
# D the largest handle displacement |T_j h_j - h_j|); a moved handle's neighbours must move by
# at least half of its displacement. Prints one line per handle; exits 1 on a failed check.
function fail(msg) { print "FAIL: " msg > "/dev/stderr"; bad = 1 }
function readoff(file, P,    n, i, line, a) {
  getline line < file
  if (line !~ /^OFF/) { fail(file " is not an OFF file"); exit 1 }
  do { getline line < file } while (line ~ /^#/ || line ~ /^[ \t]*$/)
  split(line, a, " "); n = a[1]
  for (i = 0; i < n; i++) {
    if ((getline line < file) <= 0) { fail(file ": truncated"); exit 1 }
    split(line, a, " "); P[i, 0] = a[1]; P[i, 1] = a[2]; P[i, 2] = a[3]
  }
  close(file)
  return n
}
BEGIN {
  if (ARGC != 5) { print "usage: awk -f check_deform.awk -v radius=R -v tol=F H P REST POSED"; exit 2 }
  # Handles: "rows 3 x y z ..." then "size i ...".
  RS = "\0"; getline htext < ARGV[1]; close(ARGV[1]); RS = "\n"
  nh = split(htext, t, /[ \t\n]+/); k = 1; if (t[1] == "") k = 2
  rows = t[k]; k += 2
  for (i = 0; i < rows; i++) { for (c = 0; c < 3; c++) Hp[i, c] = t[k++] }
  npoint = t[k++]
  for (i = 0; i < npoint; i++) idx[i] = t[k++]
  # Pose: one transform per handle.
  np = 0
  while ((getline line < ARGV[2]) > 0) {
    sub(/#.*/, "", line); if (line ~ /^[ \t]*$/) continue
    n = split(line, a, " ")
    if (n == 3) { split("1 0 0 " a[1] " 0 1 0 " a[2] " 0 0 1 " a[3], m, " ") }
    else if (n == 12) { for (c = 1; c <= 12; c++) m[c] = a[c] }
    else { fail("pose line with " n " numbers"); exit 1 }
    for (c = 1; c <= 12; c++) T[np, c] = m[c]
    np++
  }
  if (np != npoint) { fail("pose has " np " lines for " npoint " point handles"); exit 1 }
  nv = readoff(ARGV[3], R); nq = readoff(ARGV[4], Q)
  if (nv != nq || nv == 0) { fail("rest has " nv " vertices, posed " nq); exit 1 }
  # D: the largest handle displacement.
  D = 0
  for (j = 0; j < np; j++) {
    for (c = 0; c < 3; c++) h[c] = Hp[idx[j], c]
    d2 = 0
    for (r = 0; r < 3; r++) {
      y = T[j, 4 * r + 1] * h[0] + T[j, 4 * r + 2] * h[1] + T[j, 4 * r + 3] * h[2] + T[j, 4 * r + 4]
      d2 += (y - h[r]) ^ 2
    }
    disp[j] = sqrt(d2); if (disp[j] > D) D = disp[j]
  }
  if (D == 0) { fail("the pose moves no handle"); exit 1 }
  maxmove = 0
  for (i = 0; i < nv; i++) {
    d2 = 0; for (c = 0; c < 3; c++) d2 += (Q[i, c] - R[i, c]) ^ 2
    if (sqrt(d2) > maxmove) maxmove = sqrt(d2)
  }
  for (j = 0; j < np; j++) {
    near = 0; maxerr = 0; minmove = -1
    for (i = 0; i < nv; i++) {
      d2 = 0; for (c = 0; c < 3; c++) d2 += (R[i, c] - Hp[idx[j], c]) ^ 2
      if (d2 > radius * radius) continue
      near++; e2 = 0; mv2 = 0
      for (r = 0; r < 3; r++) {
        y = T[j, 4 * r + 1] * R[i, 0] + T[j, 4 * r + 2] * R[i, 1] + T[j, 4 * r + 3] * R[i, 2] + T[j, 4 * r + 4]
        e2 += (Q[i, r] - y) ^ 2; mv2 += (Q[i, r] - R[i, r]) ^ 2
      }
      if (sqrt(e2) > maxerr) maxerr = sqrt(e2)
      if (minmove < 0 || sqrt(mv2) < minmove) minmove = sqrt(mv2)
    }
    printf "handle %d: displacement %.4g, %d vertices within %.4g, max |p' - T p| %.4g (%.1f%% of %.4g), least motion %.4g\n", \
      j, disp[j], near, radius, maxerr, 100 * maxerr / D, D, minmove
    if (near == 0) fail("handle " j ": no surface vertex within " radius)
    else if (maxerr > tol * D) fail("handle " j ": a nearby vertex is " maxerr " from where the handle's transform takes it (limit " tol * D ")")
    else if (disp[j] > 0 && minmove < 0.5 * disp[j]) fail("handle " j ": a nearby vertex moved only " minmove " (handle moved " disp[j] ")")
  }
  printf "%d vertices; largest vertex motion %.4g, largest handle displacement %.4g\n", nv, maxmove, D
  if (maxmove < 0.9 * D) fail("the part barely bends: largest vertex motion " maxmove " < 0.9 * " D)
  exit bad
}
