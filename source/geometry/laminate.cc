#include <plyfrac/geometry/laminate.h>

#include <algorithm>
#include <cctype>
#include <stdexcept>

namespace plyfrac
{
  namespace geometry
  {
    namespace
    {
      std::string
      strip(const std::string &s)
      {
        std::string out;
        for (const char c : s)
          if (!std::isspace(static_cast<unsigned char>(c)))
            out += c;
        return out;
      }



      double
      parse_angle(const std::string &token, const std::string &sequence)
      {
        std::size_t end   = 0;
        double      angle = 0.;
        try
          {
            angle = std::stod(token, &end);
          }
        catch (...)
          {
            end = 0;
          }
        if (token.empty() || end != token.size())
          throw std::invalid_argument("cannot read the ply angle '" + token +
                                      "' in the stacking sequence '" +
                                      sequence + "'");
        return angle;
      }
    } // namespace



    std::vector<double>
    Laminate::parse_stacking_sequence(const std::string &sequence)
    {
      std::string s         = strip(sequence);
      bool        symmetric = false;
      if (!s.empty() && (s.back() == 's' || s.back() == 'S'))
        {
          symmetric = true;
          s.pop_back();
        }
      if (!s.empty() && s.front() == '[')
        {
          if (s.back() != ']')
            throw std::invalid_argument("unbalanced brackets in the stacking "
                                        "sequence '" +
                                        sequence + "'");
          s = s.substr(1, s.size() - 2);
        }
      if (s.empty())
        throw std::invalid_argument("the stacking sequence is empty");

      std::vector<double> angles;
      std::size_t         start = 0;
      while (start <= s.size())
        {
          const std::size_t slash      = std::min(s.find('/', start), s.size());
          const std::string token      = s.substr(start, slash - start);
          const std::size_t underscore = token.find('_');
          unsigned int      repeat     = 1;
          std::string       angle_text = token;
          if (underscore != std::string::npos)
            {
              angle_text              = token.substr(0, underscore);
              const std::string count = token.substr(underscore + 1);
              if (count.empty() ||
                  !std::all_of(count.begin(), count.end(), ::isdigit) ||
                  std::stoi(count) < 1)
                throw std::invalid_argument("cannot read the repeat count '" +
                                            count + "' in '" + sequence + "'");
              repeat = std::stoi(count);
            }
          const double angle = parse_angle(angle_text, sequence);
          for (unsigned int r = 0; r < repeat; ++r)
            angles.push_back(angle);
          start = slash + 1;
        }
      if (symmetric)
        {
          const std::vector<double> lower = angles;
          angles.insert(angles.end(), lower.rbegin(), lower.rend());
        }
      return angles;
    }



    double
    Laminate::thickness() const
    {
      return ply_bottom(plies.size());
    }



    double
    Laminate::ply_bottom(const unsigned int i) const
    {
      double t = 0.;
      for (unsigned int p = 0; p < i && p < plies.size(); ++p)
        t += plies[p].thickness;
      return t;
    }



    unsigned int
    Laminate::ply_at(const double t) const
    {
      double top = 0.;
      for (unsigned int p = 0; p < plies.size(); ++p)
        {
          top += plies[p].thickness;
          if (t < top)
            return p;
        }
      return plies.size() - 1;
    }



    std::vector<double>
    Laminate::cell_sizes_through_thickness() const
    {
      std::vector<double> sizes;
      for (const Ply &ply : plies)
        for (unsigned int c = 0; c < ply.cells; ++c)
          sizes.push_back(ply.thickness / ply.cells);
      return sizes;
    }
  } // namespace geometry
} // namespace plyfrac
