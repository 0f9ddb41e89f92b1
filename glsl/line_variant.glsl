// Which lines the extraction shaders look for, fixed per pipeline (src/passes/lines.rs):
// a pipeline that draws contours only holds no suggestive-contour code.
layout(constant_id = 0) const bool CONTOURS = true;
layout(constant_id = 1) const bool SUGGESTIVE = false;
// 0: count each face's segments into `offsets[face]`; 1: write them at the offsets the
// scan (line_scan.comp) made, so the list is in face order and the picture does not depend
// on thread timing; 2: one pass appending with atomicAdd (the window's, fastest).
layout(constant_id = 2) const int PHASE = 1;
