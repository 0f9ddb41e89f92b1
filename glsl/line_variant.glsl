// Which lines the extraction shaders look for, fixed per pipeline (src/passes/lines.rs):
// a pipeline that draws contours only holds no suggestive-contour code.
layout(constant_id = 0) const bool CONTOURS = true;
layout(constant_id = 1) const bool SUGGESTIVE = false;
