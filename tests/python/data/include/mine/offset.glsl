// Found through include_dirs, not beside the file that includes it.
const float kOffset = 0.25;
