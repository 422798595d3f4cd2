#pragma once
// CRandom: ARGoS3's random number categories and generators. The "argos" category is seeded
// with the experiment's random_seed. Each generator is a swarmanoid random stream named after
// what created it: a robot's controller ("fb3"), or the loop functions, and its category and
// rank ("argos", 0, 1...), so that a run gives the same numbers for any thread count and a
// reset to tick 0 gives the numbers of a fresh load.
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <argos3/core/utility/datatypes/datatypes.h>
#include <argos3/core/utility/math/angles.h>
#include <argos3/core/utility/math/range.h>

namespace argos {

class CRandom {
 public:
  class CCategory;

  class CRNG {
   public:
    // A generator of its own (not in a category), from a seed.
    explicit CRNG(UInt32 un_seed);
    // For the categories: a stream of (seed, name).
    CRNG(UInt64 un_seed, const std::string& str_name);
    CRNG(const CRNG& c_rng);
    CRNG& operator=(const CRNG& c_rng);
    ~CRNG();

    UInt32 GetSeed() const { return static_cast<UInt32>(m_unSeed); }
    // Re-seeds (the name is kept) and restarts.
    void SetSeed(UInt32 un_seed);
    // Back to the first number.
    void Reset();

    bool Bernoulli(Real f_true = 0.5);
    // In [min, max).
    CRadians Uniform(const CRange<CRadians>& c_range);
    Real Uniform(const CRange<Real>& c_range);
    SInt32 Uniform(const CRange<SInt32>& c_range);
    UInt32 Uniform(const CRange<UInt32>& c_range);
    Real Exponential(Real f_mean);
    Real Gaussian(Real f_std_dev, Real f_mean = 0.0);
    Real Rayleigh(Real f_sigma);
    Real Lognormal(Real f_sigma, Real f_mu);
    UInt32 Poisson(Real f_mean);

   private:
    friend class CCategory;
    void Reseed(UInt64 un_seed);
    struct SStream;
    UInt64 m_unSeed;
    std::string m_strName;
    std::unique_ptr<SStream> m_psStream;
  };

  class CCategory {
   public:
    CCategory(const std::string& str_id, UInt64 un_seed) : m_strId(str_id), m_unSeed(un_seed) {}
    const std::string& GetId() const { return m_strId; }
    UInt64 GetSeed() const { return m_unSeed; }
    // Re-seeds every generator of the category from the new seed (ResetRNGs restarts them).
    void SetSeed(UInt64 un_seed);
    CRNG* CreateRNG();
    void ReleaseRNG(CRNG* pc_rng);
    // Every generator back to its first number.
    void ResetRNGs();

   private:
    friend class CRandom;
    std::string m_strId;
    UInt64 m_unSeed;
    std::vector<std::unique_ptr<CRNG>> m_vecRNGs;
    std::map<std::string, UInt32> m_mapRanks;  // creator -> generators it made
  };

  static CCategory& CreateCategory(const std::string& str_category, UInt64 un_seed);
  static void RemoveCategory(const std::string& str_category);
  static bool ExistsCategory(const std::string& str_category);
  static CCategory& GetCategory(const std::string& str_category);
  static UInt64 GetSeedOf(const std::string& str_category);
  static void SetSeedOf(const std::string& str_category, UInt64 un_seed);
  // A new generator of the category (created, with seed 0, if it does not exist).
  static CRNG* CreateRNG(const std::string& str_category = "argos");
  static void ReleaseRNG(const std::string& str_category, CRNG* pc_rng);
  static void ResetRNGs(const std::string& str_category);
};

}  // namespace argos
