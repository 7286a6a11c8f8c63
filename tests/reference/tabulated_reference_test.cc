// TabulatedReference (src/tsm/reference/tabulated_reference.h): at its
// instants it returns the inner reference's samples bit for bit, elsewhere
// it asks the inner reference.
#include "tsm/reference/tabulated_reference.h"

#include <gtest/gtest.h>

#include <cstring>
#include <memory>
#include <vector>

#include "tsm/reference/sinusoid_reference.h"

namespace tsm {
namespace {

Vec V2(double a, double b) {
  Vec v(2);
  v << a, b;
  return v;
}

bool SameBits(const Vec& a, const Vec& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), sizeof(double) * a.size()) == 0;
}

bool SameSample(const ReferenceSample& a, const ReferenceSample& b) {
  return SameBits(a.q, b.q) && SameBits(a.qdot, b.qdot) && SameBits(a.qddot, b.qddot);
}

// Counts the calls that reach it.
class Counting final : public Reference {
 public:
  explicit Counting(std::shared_ptr<const Reference> inner) : inner_(std::move(inner)) {}
  int dof() const override { return inner_->dof(); }
  mutable int calls = 0;

 protected:
  void DoEvaluate(double t, ReferenceSample& out) const override {
    ++calls;
    inner_->EvaluateInto(t, out);
  }

 private:
  std::shared_ptr<const Reference> inner_;
};

std::shared_ptr<const Reference> PaperReference() {
  return std::make_shared<SinusoidReference>(
      V2(0.0, 0.0), std::vector<SinusoidTerm>{{V2(0.6, 1.0), V2(1.5, 2.0), V2(0.0, 0.0)}});
}

TEST(TabulatedReferenceTest, StoredInstantsMatchTheInnerReferenceBitForBit) {
  const auto inner = PaperReference();
  const double h = 6.0 / 7;  // a step that is not a binary fraction
  std::vector<double> instants;
  for (int k = 0; k < 7; ++k) {
    instants.push_back(k * h);
    instants.push_back(k * h + 0.5 * h);
    instants.push_back(k * h + h);  // may differ from (k + 1) h by rounding
  }
  auto counting = std::make_shared<Counting>(inner);
  const TabulatedReference table(counting, instants, h / 2.0);
  const int built = counting->calls;
  EXPECT_LE(built, static_cast<int>(instants.size()));
  for (double t : instants) EXPECT_TRUE(SameSample(table.Evaluate(t), inner->Evaluate(t))) << t;
  EXPECT_EQ(counting->calls, built);  // all from the table
  EXPECT_EQ(table.dof(), 2);
}

TEST(TabulatedReferenceTest, OtherInstantsGoToTheInnerReference) {
  const auto inner = PaperReference();
  auto counting = std::make_shared<Counting>(inner);
  const TabulatedReference table(counting, {0.0, 0.5, 1.0}, 0.5);
  const int built = counting->calls;
  for (double t : {0.25, std::nextafter(0.5, 1.0), 1.5, 100.0, -0.5}) {
    EXPECT_TRUE(SameSample(table.Evaluate(t), inner->Evaluate(t))) << t;
  }
  EXPECT_EQ(counting->calls, built + 5);
}

TEST(TabulatedReferenceTest, RejectsANonPositiveSpacing) {
  EXPECT_ANY_THROW(TabulatedReference(PaperReference(), {0.0}, 0.0));
}

}  // namespace
}  // namespace tsm
