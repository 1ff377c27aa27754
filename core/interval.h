// Interval arithmetic that bounds what the CPU evaluator computes (docs/MATH.md "Interval analysis
// of a graph"). Every operation bounds the *rounded* double result of the evaluator's own formula,
// not only the exact real one: each end is computed with the same IEEE operation the evaluator
// performs, and rounding to nearest is monotone (x ≤ y ⇒ fl(x) ≤ fl(y)), so it bounds the rounded
// value. Library functions that are not correctly rounded (sin, pow) are widened by a few ulps.
#pragma once

namespace relevo {

// A closed interval [lo, hi]. A bounded interval (both ends finite) promises a real value inside
// it, never NaN. An infinite end promises nothing: the value may be ±inf or NaN as well, so every
// operation below answers entire() for such an input unless it knows better.
struct Interval {
    double lo = 0.0;
    double hi = 0.0;

    static Interval point(double x);  // [x, x]; a non-finite x gives entire()
    static Interval entire();         // [−inf, inf]: nothing known
    bool bounded() const;             // both ends finite and lo ≤ hi
    // Whether the evaluator's value x is allowed by the interval: inside a bounded one, anything
    // (NaN included) for one with an infinite end.
    bool admits(double x) const;
    double width() const;      // hi − lo (inf when not bounded)
    double magnitude() const;  // max |x| over the interval (inf when not bounded)
    bool operator==(const Interval&) const = default;
};

// The four IEEE operations, as the evaluator writes them (a + b, a − b, a · b, a / b). Division by
// an interval holding 0 gives entire(): the quotient may be ±inf, or NaN for 0 / 0.
Interval operator+(const Interval& a, const Interval& b);
Interval operator-(const Interval& a, const Interval& b);
Interval operator*(const Interval& a, const Interval& b);
Interval operator/(const Interval& a, const Interval& b);

namespace interval {

Interval hull(const Interval& a, const Interval& b);       // smallest interval holding both
Interval intersect(const Interval& a, const Interval& b);  // of two bounds of one value (never empty then)
Interval min(const Interval& a, const Interval& b);        // std::min(a, b)
Interval max(const Interval& a, const Interval& b);        // std::max(a, b)
Interval abs(const Interval& x);                           // std::abs(x)
Interval square(const Interval& x);                        // x · x of one value (never negative)
Interval powPositivePart(const Interval& x, double exponent);  // std::pow(std::max(x, 0.0), exponent), exponent > 0
Interval sin(const Interval& x);                               // std::sin(x): the exact range when narrower than 2π
Interval clamp(const Interval& x, double lo, double hi);       // std::min(std::max(x, lo), hi)
Interval mix(const Interval& a, const Interval& b, const Interval& t);  // a · (1 − t) + b · t
// outMin + (x − inMin) · (outMax − outMin) / (inMax − inMin); inMax = inMin gives entire().
Interval remap(const Interval& x, double inMin, double inMax, double outMin, double outMax);
// Widens both ends by `ulps` units in the last place (for results of functions that are faithful,
// not correctly rounded).
Interval widenUlps(const Interval& x, int ulps);

}  // namespace interval
}  // namespace relevo
