#pragma once
// The one switch between Mesa's two framebuffer orientations (docs/rasterization.md).
//
// Mesa's state tracker treats a window-system buffer as "Y = 0 at the top": it flips
// the viewport (y_fb = H - y_w) and sets the rasterizer's bottom_edge_rule = 1. A user
// FBO is "Y = 0 at the bottom": y_fb = y_w and bottom_edge_rule = 0. llvmpipe snaps and
// applies its fill rule in y_fb, so the two differ only where rounding ties fall.
// In GL window coordinates both include left edges and bottom edges.
namespace phongdiff::software {

// false: user FBO (what the GL reference renders into); true: window-system buffer.
inline constexpr bool kFramebufferYZeroTop = false;

// llvmpipe's setup->bottom_edge_rule follows the orientation, as in Mesa.
inline constexpr bool kBottomEdgeRule = kFramebufferYZeroTop;

// Sub-pixel precision of the snapped vertex positions (llvmpipe's FIXED_ORDER).
inline constexpr int kFixedOrder = 8;
inline constexpr int kFixedOne = 1 << kFixedOrder;

}  // namespace phongdiff::software
