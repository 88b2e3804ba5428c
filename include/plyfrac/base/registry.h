#ifndef plyfrac_base_registry_h
#define plyfrac_base_registry_h

#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace plyfrac
{
  /**
   * The named alternatives of an input entry, e.g. the interlaminar laws
   * (interface::interface_law_registry()) or the ply material models
   * (material::material_model_registry()): name -> description and
   * creator. The entries keep the order in which they were added; that
   * order is the order of the entry's Patterns::Selection (selection())
   * and of its help text (enumeration()), so the input and the printed
   * parameters follow from the one list of add() calls.
   */
  template <typename Creator>
  class Registry
  {
  public:
    struct Entry
    {
      /// The name in the input file.
      std::string name;
      /// What the alternative is, for the help text (may be empty).
      std::string description;
      /// Builds the object.
      Creator create;
    };

    /// @p kind names the alternatives in messages ("interface law").
    explicit Registry(const std::string &kind)
        : kind(kind)
    {}

    /// Append @p name; throws std::logic_error if it is registered already.
    void
    add(const std::string &name,
        const std::string &description,
        const Creator     &create)
    {
      if (find(name) != nullptr)
        throw std::logic_error("The " + kind + " \"" + name +
                               "\" is registered twice.");
      list.push_back(Entry{name, description, create});
    }

    /// The entry of @p name, nullptr if there is none.
    const Entry *
    find(const std::string &name) const
    {
      for (const Entry &e : list)
        if (e.name == name)
          return &e;
      return nullptr;
    }

    /// The entry of @p name; throws std::invalid_argument naming the
    /// registered names if there is none.
    const Entry &
    get(const std::string &name) const
    {
      if (const Entry *e = find(name))
        return *e;
      std::string expected;
      for (const Entry &e : list)
        expected += (expected.empty() ? "\"" : ", \"") + e.name + "\"";
      throw std::invalid_argument("Unknown " + kind + " \"" + name +
                                  "\": expected one of " + expected + ".");
    }

    /// The entries in the order of registration.
    const std::vector<Entry> &
    entries() const
    {
      return list;
    }

    /// The names in the order of registration.
    std::vector<std::string>
    names() const
    {
      std::vector<std::string> result;
      for (const Entry &e : list)
        result.push_back(e.name);
      return result;
    }

    /// "a|b|c" (for Patterns::Selection).
    std::string
    selection() const
    {
      std::string text;
      for (const Entry &e : list)
        text += (text.empty() ? "" : "|") + e.name;
      return text;
    }

    /**
     * "'a' (description of a), 'b' or 'c' (description of c)" for a help
     * text: names in quotes, each followed by its description in
     * parentheses unless that is empty, the last one joined with "or".
     */
    std::string
    enumeration() const
    {
      std::string text;
      for (std::size_t i = 0; i < list.size(); ++i)
        {
          if (i > 0)
            text += (i + 1 == list.size() ? " or " : ", ");
          text += "'" + list[i].name + "'";
          if (!list[i].description.empty())
            text += " (" + list[i].description + ")";
        }
      return text;
    }

  private:
    std::string        kind;
    std::vector<Entry> list;
  };
} // namespace plyfrac

#endif
