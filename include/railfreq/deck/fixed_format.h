#pragma once
/// FORMAT FIXED: unnamed fixed-column records read as a Fortran formatted READ would.
///
/// Edit descriptors (ParseFortranFormat): rFw.d, rEw.d, rDw.d, rGw.d (reals), rIw (integer),
/// rLw (logical), nX (skip n columns); r is a repeat count, items separated by commas,
/// e.g. "3I2", "7F10.4", "4I2,3I1", "F10.5,I10,F10.2".
///
/// Field rules (ReadFortranField), chosen to match FORTRAN 77 list-free formatted input:
///   - blanks inside a numeric field are ignored (BN); an all-blank field reads as 0;
///   - Fw.d without a decimal point has d implied decimals: "12345" under F7.3 is 12.345;
///     an explicit point overrides d ("1.5" under F7.3 is 1.5); an exponent (E, D, or a
///     bare sign: "15+2") scales the result;
///   - Lw: the first non-blank character after an optional '.' decides, T/t true, F/f false;
///     an all-blank L field reads as false;
///   - a record shorter than its format is padded with blanks (so missing fields are 0).
/// Text that is not a number of the descriptor's kind is passed through trimmed, so schema
/// validation reports it ("expected a real number, got 'ab'") at its true line and column.
///
/// Records (FixedRecordReader): each Read… call is one READ statement and starts a new
/// record (line). When a format is exhausted before its list (arrays longer than the
/// repeat count, e.g. 20 values under 8F10.5), reading continues on the next record with
/// the format restarted, as Fortran format reversion does. Blank lines and lines whose
/// first non-blank character is '$' are skipped; text from a '$' to the end of a record
/// is a comment; a record's text before the comment must be UTF-8 (reader.h). Non-blank
/// text after the last field a READ consumed from a record is an error (it usually means
/// a count such as NDF, N1 or INTDIM disagrees with the data).
/// Each value becomes a Field at the column of its first non-blank character (the field's
/// first column if blank), under a Card named after the variable. Columns are data here:
/// no '&' continuation, no &param substitution, no NAME=value inside fixed records.
#include <string>
#include <string_view>
#include <vector>

#include "railfreq/deck/card.h"

namespace railfreq::deck {

/// One edit descriptor, repeat counts expanded.
struct EditDescriptor {
  char kind = 'F';   ///< 'F' (also for E, D, G), 'I', 'L' or 'X'
  int width = 0;     ///< w, columns
  int decimals = 0;  ///< d of Fw.d (implied decimals); 0 otherwise
};

/// @throws std::invalid_argument on a malformed format (a programming error, not a deck error).
std::vector<EditDescriptor> ParseFortranFormat(std::string_view format);

/// Canonical text of one field of exactly `descriptor.width` characters (see rules above):
/// ReadFortranField("  12345", F7.3) == "12.345", ("       ", I7) == "0", (" .TRUE.", L7) == "T".
std::string ReadFortranField(std::string_view raw, const EditDescriptor& descriptor);

class FixedRecordReader {
 public:
  /// `lines` follow the FORMAT FIXED card; lines[0] is line `first_line` of `file`.
  FixedRecordReader(std::vector<std::string> lines, std::string file, int first_line);

  /// One READ of one value per name, e.g. ReadCards("3I2", {"NDF", "IFREQ", "N1"}):
  /// returns one single-valued Card per name.
  /// @throws DeckError at the end of the file if the records run out, or on stray text.
  std::vector<Card> ReadCards(std::string_view format, const std::vector<std::string>& names);
  /// One READ of `count` >= 1 values into one Card, e.g. ReadArray("8F10.4", "FL", ndf + 1).
  Card ReadArray(std::string_view format, const std::string& name, int count);

  /// Every card read so far, in order.
  const std::vector<Card>& cards() const { return cards_; }
  /// Number of lines consumed so far (records and skipped lines).
  int lines_consumed() const { return static_cast<int>(next_line_); }

 private:
  std::vector<Field> ReadValues(const std::vector<EditDescriptor>& format,
                                std::string_view format_text,
                                const std::vector<std::string>& names, int count);
  bool NextRecord();

  std::vector<std::string> lines_;
  std::string file_;
  int first_line_;
  size_t next_line_ = 0;   // index of the next unread line
  std::string record_;     // current record, comment removed
  int record_line_ = 0;    // its line number
  std::vector<Card> cards_;
};

}  // namespace railfreq::deck
