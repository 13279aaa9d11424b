#include "dartplan/railway/explanation.hpp"

#include <map>

namespace dartplan::railway {

namespace {

std::string listed(const std::vector<std::string>& items) {
  std::string text;
  for (std::size_t i = 0; i < items.size(); ++i) text += (i == 0 ? "" : i + 1 == items.size() ? " and " : ", ") + items[i];
  return text;
}

std::string as_fact(const FactNames& fact) {
  std::string text = "(" + fact.first;
  for (const std::string& a : fact.second) text += " " + a;
  return text + ")";
}

// One phrase per fact, and the sentence that joins the phrases of one kind.
struct Kind {
  std::string key;     // what the phrases of one sentence share
  std::string phrase;  // this fact's part of it
};

Kind kind_of(const FactNames& fact) {
  const std::vector<std::string>& a = fact.second;
  const std::string& p = fact.first;
  if (p == "track-gauge" && a.size() == 3) return {"not " + a[2] + " gauge", a[0] + "\u2013" + a[1]};
  if (p == "track-clear" && a.size() == 2) return {"blocked", a[0] + "\u2013" + a[1]};
  if (p == "connected" && a.size() == 2) return {"not connected", a[0] + "\u2013" + a[1]};
  if (p == "train-gauge" && a.size() == 2) return {"train not " + a[1] + " gauge", a[0]};
  if (p == "train-not-blocked" && a.size() == 2) return {"blocked:" + a[0], a[1]};
  if (p == "engine-not-damaged" && a.size() == 2) return {"damaged:" + a[0], a[1]};
  return {"other", as_fact(fact)};
}

std::string sentence(const std::string& key, const std::vector<std::string>& phrases) {
  const bool one = phrases.size() == 1;
  const std::string are = one ? " is " : " are ";
  if (key == "blocked") return (one ? "the track " : "the tracks ") + listed(phrases) + are + "blocked";
  if (key == "not connected") return listed(phrases) + are + "not connected";
  if (key.rfind("blocked:", 0) == 0) return key.substr(8) + " is blocked at " + listed(phrases);
  if (key.rfind("damaged:", 0) == 0) return key.substr(8) + "'s engine is damaged at " + listed(phrases);
  if (key.rfind("train not ", 0) == 0) return listed(phrases) + are + key.substr(6);
  if (key == "other") return listed(phrases) + (one ? " does not hold" : " do not hold");
  return (one ? "the track " : "the tracks ") + listed(phrases) + are + key;  // "not broad gauge"
}

}  // namespace

std::string describe_missing_facts(const std::vector<FactNames>& facts) {
  std::vector<std::string> order;
  std::map<std::string, std::vector<std::string>> phrases;
  for (const FactNames& fact : facts) {
    const Kind kind = kind_of(fact);
    if (phrases.count(kind.key) == 0) order.push_back(kind.key);
    phrases[kind.key].push_back(kind.phrase);
  }
  std::string text;
  for (const std::string& key : order) text += (text.empty() ? "" : "; ") + sentence(key, phrases[key]);
  return text;
}

}  // namespace dartplan::railway
