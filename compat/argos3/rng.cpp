// CRandom over swarmanoid's random streams. A generator is named after its creator (a robot
// id, or "" for the loop functions and the embedding), its category and its rank among what
// that creator made in the category: (category seed, name) gives the same numbers whatever the
// thread count, and re-seeding a category (a reset with a new seed) re-derives every stream.
#include <argos3/core/utility/configuration/argos_exception.h>
#include <argos3/core/utility/math/rng.h>

#include <cmath>
#include <mutex>

#include "common/utility/random.h"
#include "compat/argos3/robot_context.h"

namespace argos {
namespace compat {
namespace {

thread_local std::string t_robot;

}  // namespace

CRobotContext::CRobotContext(const std::string& str_robot_id) : m_strPrevious(t_robot) { t_robot = str_robot_id; }
CRobotContext::~CRobotContext() { t_robot = m_strPrevious; }
const std::string& CRobotContext::Current() { return t_robot; }

}  // namespace compat

struct CRandom::CRNG::SStream {
  swarmanoid::RandomStream Stream;
};

namespace {

std::mutex g_random_mutex;
std::map<std::string, std::unique_ptr<CRandom::CCategory>>& Categories() {
  static std::map<std::string, std::unique_ptr<CRandom::CCategory>> categories;
  return categories;
}

CRandom::CCategory& Find(const std::string& str_category) {
  auto it = Categories().find(str_category);
  if (it == Categories().end())
    THROW_ARGOSEXCEPTION("unknown random number category \"" << str_category
                                                            << "\" (create it first with CRandom::CreateCategory)");
  return *it->second;
}

}  // namespace

CRandom::CRNG::CRNG(UInt32 un_seed) : CRNG(static_cast<UInt64>(un_seed), "") {}
CRandom::CRNG::CRNG(UInt64 un_seed, const std::string& str_name)
    : m_unSeed(un_seed), m_strName(str_name), m_psStream(new SStream{swarmanoid::RandomStream(un_seed, str_name)}) {}
CRandom::CRNG::CRNG(const CRNG& c_rng)
    : m_unSeed(c_rng.m_unSeed), m_strName(c_rng.m_strName), m_psStream(new SStream(*c_rng.m_psStream)) {}
CRandom::CRNG& CRandom::CRNG::operator=(const CRNG& c_rng) {
  m_unSeed = c_rng.m_unSeed;
  m_strName = c_rng.m_strName;
  *m_psStream = *c_rng.m_psStream;
  return *this;
}
CRandom::CRNG::~CRNG() = default;

void CRandom::CRNG::Reseed(UInt64 un_seed) {
  m_unSeed = un_seed;
  m_psStream->Stream = swarmanoid::RandomStream(un_seed, m_strName);
}
void CRandom::CRNG::SetSeed(UInt32 un_seed) { Reseed(un_seed); }
void CRandom::CRNG::Reset() { m_psStream->Stream.Reset(); }

bool CRandom::CRNG::Bernoulli(Real f_true) { return m_psStream->Stream.Bernoulli(f_true); }

CRadians CRandom::CRNG::Uniform(const CRange<CRadians>& c_range) {
  return CRadians(m_psStream->Stream.Uniform(c_range.GetMin().GetValue(), c_range.GetMax().GetValue()));
}
Real CRandom::CRNG::Uniform(const CRange<Real>& c_range) {
  return m_psStream->Stream.Uniform(c_range.GetMin(), c_range.GetMax());
}
SInt32 CRandom::CRNG::Uniform(const CRange<SInt32>& c_range) {
  if (c_range.GetMax() <= c_range.GetMin()) return c_range.GetMin();
  return static_cast<SInt32>(m_psStream->Stream.UniformInt(c_range.GetMin(), static_cast<std::int64_t>(c_range.GetMax()) - 1));
}
UInt32 CRandom::CRNG::Uniform(const CRange<UInt32>& c_range) {
  if (c_range.GetMax() <= c_range.GetMin()) return c_range.GetMin();
  return static_cast<UInt32>(m_psStream->Stream.UniformInt(c_range.GetMin(), static_cast<std::int64_t>(c_range.GetMax()) - 1));
}
Real CRandom::CRNG::Exponential(Real f_mean) { return -f_mean * std::log(1.0 - m_psStream->Stream.Uniform01()); }
Real CRandom::CRNG::Gaussian(Real f_std_dev, Real f_mean) { return m_psStream->Stream.Gaussian(f_mean, f_std_dev); }
Real CRandom::CRNG::Rayleigh(Real f_sigma) {
  return f_sigma * std::sqrt(-2.0 * std::log(1.0 - m_psStream->Stream.Uniform01()));
}
Real CRandom::CRNG::Lognormal(Real f_sigma, Real f_mu) {
  return std::exp(f_mu + f_sigma * m_psStream->Stream.Gaussian(0.0, 1.0));
}
// Knuth's multiplication method, over chunks of mean 30 (Poisson variables add up).
UInt32 CRandom::CRNG::Poisson(Real f_mean) {
  UInt32 total = 0;
  while (f_mean > 0) {
    const Real chunk = std::min(f_mean, 30.0);
    f_mean -= chunk;
    const Real limit = std::exp(-chunk);
    Real product = m_psStream->Stream.Uniform01();
    while (product > limit) {
      ++total;
      product *= m_psStream->Stream.Uniform01();
    }
  }
  return total;
}

void CRandom::CCategory::SetSeed(UInt64 un_seed) {
  m_unSeed = un_seed;
  for (auto& rng : m_vecRNGs) rng->Reseed(un_seed);
}

CRandom::CRNG* CRandom::CCategory::CreateRNG() {
  const std::string& creator = compat::CRobotContext::Current();
  const UInt32 rank = m_mapRanks[creator]++;
  m_vecRNGs.push_back(std::make_unique<CRNG>(m_unSeed, creator + "/argos3/" + m_strId + "/" + std::to_string(rank)));
  return m_vecRNGs.back().get();
}

void CRandom::CCategory::ReleaseRNG(CRNG* pc_rng) {
  for (auto it = m_vecRNGs.begin(); it != m_vecRNGs.end(); ++it)
    if (it->get() == pc_rng) {
      m_vecRNGs.erase(it);
      return;
    }
}

void CRandom::CCategory::ResetRNGs() {
  for (auto& rng : m_vecRNGs) rng->Reset();
}

CRandom::CCategory& CRandom::CreateCategory(const std::string& str_category, UInt64 un_seed) {
  std::lock_guard lock(g_random_mutex);
  auto& slot = Categories()[str_category];
  if (slot) THROW_ARGOSEXCEPTION("random number category \"" << str_category << "\" already exists");
  slot = std::make_unique<CCategory>(str_category, un_seed);
  return *slot;
}

void CRandom::RemoveCategory(const std::string& str_category) {
  std::lock_guard lock(g_random_mutex);
  Categories().erase(str_category);
}

bool CRandom::ExistsCategory(const std::string& str_category) {
  std::lock_guard lock(g_random_mutex);
  return Categories().count(str_category) != 0;
}

CRandom::CCategory& CRandom::GetCategory(const std::string& str_category) {
  std::lock_guard lock(g_random_mutex);
  return Find(str_category);
}

UInt64 CRandom::GetSeedOf(const std::string& str_category) {
  std::lock_guard lock(g_random_mutex);
  return Find(str_category).GetSeed();
}

void CRandom::SetSeedOf(const std::string& str_category, UInt64 un_seed) {
  std::lock_guard lock(g_random_mutex);
  Find(str_category).SetSeed(un_seed);
}

CRandom::CRNG* CRandom::CreateRNG(const std::string& str_category) {
  std::lock_guard lock(g_random_mutex);
  return Find(str_category).CreateRNG();
}

void CRandom::ReleaseRNG(const std::string& str_category, CRNG* pc_rng) {
  std::lock_guard lock(g_random_mutex);
  Find(str_category).ReleaseRNG(pc_rng);
}

void CRandom::ResetRNGs(const std::string& str_category) {
  std::lock_guard lock(g_random_mutex);
  Find(str_category).ResetRNGs();
}

}  // namespace argos

namespace argos::compat {

// The categories of simulations that ended are kept: their generators may still be pointed to
// by objects being torn down (a few bytes per simulation).
namespace {
// The simulation the "argos" category belongs to (an address: forgotten when that simulation
// goes, since the next one may be made at the same address).
const void* g_argos_owner = nullptr;
}  // namespace

void UseArgosCategory(const void* simulation, std::uint64_t seed) {
  static std::vector<std::unique_ptr<CRandom::CCategory>> ended;
  std::lock_guard lock(g_random_mutex);
  auto& slot = Categories()["argos"];
  if (slot && g_argos_owner == simulation) return;
  if (slot) ended.push_back(std::move(slot));
  slot = std::make_unique<CRandom::CCategory>("argos", seed);
  g_argos_owner = simulation;
}

void ForgetArgosCategory(const void* simulation) {
  std::lock_guard lock(g_random_mutex);
  if (g_argos_owner == simulation) g_argos_owner = nullptr;
}

}  // namespace argos::compat
