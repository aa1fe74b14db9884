#pragma once
// The published constants of ꟻLIP (Andersson et al. 2020, 2021) in the float form the
// reference implementation uses them, so that the same arithmetic gives the same values.
namespace phongdiff::compare::flipconst {

inline constexpr float kPi = 3.14159265358979f;
inline constexpr float kPiSquared = kPi * kPi;

// Colour pipeline: HyAB distance raised to kQc, remapped so that the share kPc of the
// largest distance (green to blue) maps to kPt.
inline constexpr float kQc = 0.7f;
inline constexpr float kPc = 0.4f;
inline constexpr float kPt = 0.95f;
// Feature pipeline: the edge and point detectors' Gaussian has sigma kW / 2 degrees; the
// feature difference is raised to kQf.
inline constexpr float kW = 0.082f;
inline constexpr float kQf = 0.5f;

// The contrast sensitivity functions as sums of Gaussians a sqrt(pi / b) exp(-pi^2 x^2 / b)
// (x in degrees), per channel of YCxCz: achromatic, red-green, blue-yellow.
inline constexpr float kA1[3] = {1.0f, 1.0f, 34.1f};
inline constexpr float kB1[3] = {0.0047f, 0.0053f, 0.04f};
inline constexpr float kA2[3] = {0.0f, 0.0f, 13.5f};
inline constexpr float kB2[3] = {1.0e-5f, 1.0e-5f, 0.025f};

// D65 white and its inverse (XYZ of linear sRGB white).
inline constexpr float kWhite[3] = {0.950428545f, 1.000000000f, 1.088900371f};
inline constexpr float kInverseWhite[3] = {1.052156925f, 1.000000000f, 0.918357670f};

// Linear sRGB (D65) to CIE XYZ and back.
inline constexpr float kRgbToXyz[3][3] = {
    {10135552.0f / 24577794.0f, 8788810.0f / 24577794.0f, 4435075.0f / 24577794.0f},
    {2613072.0f / 12288897.0f, 8788810.0f / 12288897.0f, 887015.0f / 12288897.0f},
    {1425312.0f / 73733382.0f, 8788810.0f / 73733382.0f, 70074185.0f / 73733382.0f}};
inline constexpr float kXyzToRgb[3][3] = {{3.241003275f, -1.537398934f, -0.498615861f},
                                          {-0.969224334f, 1.875930071f, 0.041554224f},
                                          {0.055639423f, -0.204011202f, 1.057148933f}};

// Rec. 709 luminance of linear RGB.
inline constexpr float kLuminance[3] = {0.2126f, 0.7152f, 0.0722f};

// Tone mappers as (c0 x^2 + c1 x + c2) / (c3 x^2 + c4 x + c5): Reinhard (used for the
// exposure range only; its curve is applied on luminance), ACES (Narkowicz's fit with 0.6
// pre-exposure), Hable.
inline constexpr float kToneCurves[3][6] = {
    {0.0f, 1.0f, 0.0f, 0.0f, 1.0f, 1.0f},
    {0.6f * 0.6f * 2.51f, 0.6f * 0.03f, 0.0f, 0.6f * 0.6f * 2.43f, 0.6f * 0.59f, 0.14f},
    {0.231683f, 0.013791f, 0.0f, 0.18f, 0.3f, 0.018f}};
// HDR-FLIP's exposure range puts this tone-mapped value at the largest and median luminance.
inline constexpr float kExposureTarget = 0.85f;

}  // namespace phongdiff::compare::flipconst
