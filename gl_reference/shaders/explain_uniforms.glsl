// `phongdiff explain` (docs/explain.md), first in every stage of the explain variants
// (PHONGDIFF_EXPLAIN): what one scissored pass at the pixel records in attachments 2-5.
// uExplainLight: -2 the interpolants; -1 ambient, the sum before the clamp and the unit
// normal; i >= 0 light i's terms. uExplainVertex: gouraud, whose vertex's terms (0-2).
// uPeelAfter (PHONGDIFF_PEEL): only fragments later in the draw order than it pass.
uniform int uExplainLight;
uniform int uExplainVertex;
uniform int uPeelAfter;
