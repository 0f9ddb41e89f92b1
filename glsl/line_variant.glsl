// Which lines the extraction shaders look for, fixed per pipeline (src/passes/lines/variant.rs):
// a pipeline that draws contours only holds no code for the other line types.
layout(constant_id = 0) const bool CONTOURS = true;
layout(constant_id = 1) const bool SUGGESTIVE = false;
// 0: count each face's segments into `offsets[face]`; 1: write them at the offsets the
// scan (line_scan.comp) made, so the list is in face order and the picture does not depend
// on thread timing; 2: one pass appending with atomicAdd (the window's, fastest).
layout(constant_id = 2) const int PHASE = 1;
layout(constant_id = 3) const bool RIDGES = false;
layout(constant_id = 4) const bool VALLEYS = false;
layout(constant_id = 5) const bool APPARENT_RIDGES = false;
layout(constant_id = 6) const bool PRINCIPAL_HIGHLIGHTS = false;
layout(constant_id = 7) const bool SUGGESTIVE_HIGHLIGHTS = false;
layout(constant_id = 8) const bool CREASES = false;
layout(constant_id = 9) const bool BOUNDARIES = false;
layout(constant_id = 10) const bool MATERIAL_BOUNDARIES = false;
layout(constant_id = 11) const bool OUTLINE_EDGES = false;
