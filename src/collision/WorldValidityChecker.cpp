#include "ompl_dirt/collision/WorldValidityChecker.h"

#include "ompl_dirt/vehicle/TreadedVehicle.h"

#include <cmath>

namespace ompl_dirt
{
    namespace
    {
        /// The Taylor coefficients of cos r and sin r / r in powers of r^2: (-1)^n / (2n)! and (-1)^n / (2n + 1)!.
        constexpr int kTaylorTerms = 9;
        struct TaylorTerms
        {
            double values[kTaylorTerms];
            constexpr double operator[](int n) const
            {
                return values[n];
            }
        };
        constexpr TaylorTerms taylorTerms(int firstPower)
        {
            TaylorTerms terms{};
            double term = 1.0;
            for (int k = 1; k <= firstPower; ++k)
                term /= k;
            for (int n = 0; n < kTaylorTerms; ++n)
            {
                terms.values[n] = term;
                const int power = 2 * n + firstPower;
                term = -term / ((power + 1.0) * (power + 2.0));
            }
            return terms;
        }
        constexpr TaylorTerms kCosTerms = taylorTerms(0), kSinTerms = taylorTerms(1);

        /// cos and sin of `angle` (rad) within about 1e-15 of the library's for |angle| <= 1e3, several times
        /// faster than glibc's sincos: the remainder modulo pi / 2 (pi / 2 in two parts, Cody and Waite) through
        /// the Taylor polynomials of degree 16 and 17, whose truncation error at pi / 4 is below 1e-16. Larger
        /// angles take the library's functions.
        void unitVector(double angle, double &c, double &s)
        {
            if (!(std::abs(angle) <= 1e3))
            {
                c = std::cos(angle);
                s = std::sin(angle);
                return;
            }
            constexpr double kTwoOverPi = 0.63661977236758134308;
            constexpr double kHalfPiHigh = 1.5707963267341256;        // pi / 2 to 33 bits: exact times any quadrant
            constexpr double kHalfPiLow = 6.077100506506192601e-11;  // pi / 2 - kHalfPiHigh
            const double scaled = angle * kTwoOverPi;
            const int quadrant = static_cast<int>(scaled + std::copysign(0.5, scaled));
            const double r = (angle - quadrant * kHalfPiHigh) - quadrant * kHalfPiLow;
            // Estrin's scheme, for a short chain of dependent operations.
            const double r2 = r * r, r4 = r2 * r2, r8 = r4 * r4;
            const auto series = [&](const TaylorTerms &t) {
                return (t[0] + t[1] * r2) + r4 * (t[2] + t[3] * r2) +
                       r8 * ((t[4] + t[5] * r2) + r4 * (t[6] + t[7] * r2) + r8 * t[8]);
            };
            // Quadrant q turns (cos r, sin r) by q quarter turns, without a branch on q.
            const double values[2] = {series(kCosTerms), r * series(kSinTerms)};
            const int q = quadrant & 3, swap = q & 1;
            c = (q == 1 || q == 2 ? -1.0 : 1.0) * values[swap];
            s = (q >= 2 ? -1.0 : 1.0) * values[swap ^ 1];
        }
    }  // namespace

    WorldValidityChecker::WorldValidityChecker(const ompl::base::SpaceInformationPtr &si, const World &world,
                                               const Footprint &footprint, const ValidityCheckOptions &options)
      : ompl::base::StateValidityChecker(si)
      , world_(world)
      , footprint_(footprint)
      , innerRadius_(0.5 * std::min(footprint.length, footprint.width))
      , outerRadius_(0.5 * std::hypot(footprint.length, footprint.width))
      , pieceLength_(std::max(footprint.length, footprint.width) / kPieces)
      , halfWidth_(innerRadius_)
      , coverRadius_(std::hypot(0.5 * pieceLength_, innerRadius_))
      , halfRadius_(0.5 * std::hypot(pieceLength_, halfWidth_))
      , innerOffset_(0.5 * std::abs(footprint.length - footprint.width))
      , axisTurn_(footprint.length >= footprint.width ? 0.0 : 0.5 * M_PI)
      , fcl_(world, footprint)
    {
        for (int k = 0; k < kPieces; ++k)
            pieceCentres_[k] = (k + 0.5) * pieceLength_ - 0.5 * std::max(footprint.length, footprint.width);
        // Without the grid FCL decides every state: the same answers, only slower (a pre-check must not cost
        // gigabytes for a huge world).
        const double cap = outerRadius_ + 2.0 * options.gridResolution + 0.1;
        if (options.useDistanceGrid &&
            ObstacleDistanceGrid::construction(world, options.gridResolution, cap).affordable())
            grid_.emplace(world, options.gridResolution, cap);
        if (grid_ && world_.grid && world_.obstacles.empty())
        {
            // Whole cells from the distance grid, as screenCentre() decides poses: Free where every body centred in
            // the cell stays clear by the circumscribed radius, Blocked where the inscribed disc reaches a blocked
            // cell (or the centre lies in one); the cells near walls between are left to the table's sets.
            const OccupancyGrid &map = *world_.grid;
            const double reach = map.resolution() * std::sqrt(0.5) + 1e-3;
            const double farthest = outerRadius_ + reach;
            const double nearest = innerRadius_ - reach - grid_->slack() - grid_->quantum();
            using Verdict = FootprintVerdictTable::Verdict;
            verdicts_ = std::make_unique<const FootprintVerdictTable>(world_.grid, footprint, [&](int i, int j) {
                if (map.blocked(i, j))
                    return Verdict::Blocked;
                const Point2 c = map.cellCentre(i, j);
                const double distance = grid_->distanceNear(c.x, c.y);
                return distance > farthest ? Verdict::Free : distance < nearest ? Verdict::Blocked : Verdict::Exact;
            });
        }
    }

    ValidityCheckCounters WorldValidityChecker::counters() const
    {
        return {counters_.calls.value(), counters_.outOfBounds.value(), counters_.gridFree.value(),
                counters_.gridCollision.value(), counters_.fclCalls.value()};
    }

    bool WorldValidityChecker::inBounds(double x, double y) const
    {
        return world_.inBounds({x, y});
    }

    bool WorldValidityChecker::isValid(const ompl::base::State *state) const
    {
        const TreadedState s = TreadedStateSpace::read(state);
        if (!std::isfinite(s.vLeft) || !std::isfinite(s.vRight) || !si_->satisfiesBounds(state))
        {
            counters_.calls.increment();
            counters_.outOfBounds.increment();
            return false;
        }
        return isPoseValid(s.x, s.y, s.theta);
    }

    bool WorldValidityChecker::isPoseValid(double x, double y, double theta) const
    {
        counters_.calls.increment();
        // NaN fails every comparison, so inBounds() rejects it.
        if (!std::isfinite(theta) || !inBounds(x, y))
        {
            counters_.outOfBounds.increment();
            return false;
        }
        if (!grid_)
        {
            counters_.fclCalls.increment();
            return !bodyCollides(x, y, theta);
        }
        if (verdicts_)
        {
            // One look-up decides nearly every pose on a map, without a branch on the answer.
            const FootprintVerdictTable::Verdict verdict = verdicts_->verdict(x, y, theta);
            if (verdict != FootprintVerdictTable::Verdict::Exact)
            {
                const bool free = verdict == FootprintVerdictTable::Verdict::Free;
                counters_.gridFree.add(free);
                counters_.gridCollision.add(!free);
                return free;
            }
        }
        switch (screenCentre(x, y))
        {
            case ObstacleDistanceGrid::Verdict::Free:
                counters_.gridFree.increment();
                return true;
            case ObstacleDistanceGrid::Verdict::Collision:
                counters_.gridCollision.increment();
                return false;
            case ObstacleDistanceGrid::Verdict::Unknown:
                break;
        }
        BodyFrame body{x, y, 0.0, 0.0};
        unitVector(theta + axisTurn_, body.ux, body.uy);
        const unsigned uncleared = unclearedHalves(body);
        if (uncleared == 0)
        {
            counters_.gridFree.increment();
            return true;
        }
        if (inscribedDiscCollides(body))
        {
            counters_.gridCollision.increment();
            return false;
        }
        // The cleared pieces are clear of the boxes too (the distance grid holds both), but FCL takes the body
        // whole; a world without boxes skips it at once.
        counters_.fclCalls.increment();
        return !halvesTouchBlocked(body, uncleared) && !fcl_.bodyCollides(x, y, theta);
    }

    ObstacleDistanceGrid::Verdict WorldValidityChecker::screenCentre(double x, double y) const
    {
        return grid_->classify(x, y, innerRadius_, outerRadius_);
    }

    unsigned WorldValidityChecker::unclearedHalves(const BodyFrame &body) const
    {
        using Verdict = ObstacleDistanceGrid::Verdict;
        // Across the long axis: (-uy, ux) points to the left of it.
        const double across = 0.5 * halfWidth_;
        const double leftX = -across * body.uy, leftY = across * body.ux;
        unsigned uncleared = 0;
        for (int k = 0; k < kPieces; ++k)
        {
            const double cx = body.x + pieceCentres_[k] * body.ux, cy = body.y + pieceCentres_[k] * body.uy;
            if (grid_->classify(cx, cy, 0.0, coverRadius_) == Verdict::Free)
                continue;
            if (grid_->classify(cx - leftX, cy - leftY, 0.0, halfRadius_) != Verdict::Free)
                uncleared |= 1u << (2 * k);
            if (grid_->classify(cx + leftX, cy + leftY, 0.0, halfRadius_) != Verdict::Free)
                uncleared |= 1u << (2 * k + 1);
        }
        return uncleared;
    }

    bool WorldValidityChecker::inscribedDiscCollides(const BodyFrame &body) const
    {
        using Verdict = ObstacleDistanceGrid::Verdict;
        const double ix = innerOffset_ * body.ux, iy = innerOffset_ * body.uy;
        return grid_->classify(body.x + ix, body.y + iy, innerRadius_, innerRadius_) == Verdict::Collision ||
               grid_->classify(body.x - ix, body.y - iy, innerRadius_, innerRadius_) == Verdict::Collision;
    }

    bool WorldValidityChecker::halvesTouchBlocked(const BodyFrame &body, unsigned halves) const
    {
        if (!world_.grid)
            return false;
        const double longHalf = 0.5 * kPieces * pieceLength_;
        const double vx = -body.uy, vy = body.ux;  // to the left of the long axis
        const auto corner = [&](double along, double left) {
            return Point2{body.x + along * body.ux + left * vx, body.y + along * body.uy + left * vy};
        };
        // A wall that cuts into the body often holds a half's centre: one cell's bit settles it.
        for (int k = 0; k < kPieces; ++k)
            for (int side = 0; side < 2; ++side)
                if ((halves & (1u << (2 * k + side))) != 0 &&
                    world_.grid->blockedAt(corner(pieceCentres_[k], (side == 0 ? -0.5 : 0.5) * halfWidth_)))
                    return true;
        for (int k = 0; k < kPieces; ++k)
            for (int side = 0; side < 2; ++side)
            {
                if ((halves & (1u << (2 * k + side))) == 0)
                    continue;
                const double back = k * pieceLength_ - longHalf, front = (k + 1) * pieceLength_ - longHalf;
                const double inner = 0.0, outer = side == 0 ? -halfWidth_ : halfWidth_;
                if (world_.grid->rectangleTouchesBlocked(
                        {corner(back, inner), corner(front, inner), corner(front, outer), corner(back, outer)}))
                    return true;
            }
        return false;
    }

    bool WorldValidityChecker::bodyCollides(double x, double y, double theta) const
    {
        if (world_.grid && world_.grid->touchesBlocked({{x, y}, footprint_.length, footprint_.width, theta}))
            return true;
        return fcl_.bodyCollides(x, y, theta);
    }

    bool WorldValidityChecker::isPoseValidFclOnly(double x, double y, double theta) const
    {
        if (!std::isfinite(theta) || !inBounds(x, y))
            return false;
        return !bodyCollides(x, y, theta);
    }
}  // namespace ompl_dirt
