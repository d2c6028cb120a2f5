// SPDX-License-Identifier: AGPL-3.0-or-later
/// Nastran bulk-data decks (.bdf): the mesh exchange format of the paper (§3.5 "exported in a
/// neutral format file such as a Nastran input deck"), one property id (PID) per mesh
/// collector (§5), and the splice that re-assembles a locally re-meshed deck (§5.4).
///
/// The deck that write_bdf writes (fixed small field, 8 characters; one card per line plus
/// at most one continuation line):
///
///   $ vtmesh bulk data: 8 GRID, 2 elements, 2 mesh collectors (one property id each)
///   $ <title>                                      header: no time, no host; title optional
///   BEGIN BULK
///   MAT1           1 210000.             0.3       MID E G(blank) NU
///   $ PID 1: block                                 property comment (if any)
///   PSOLID         1       1                       PID MID
///   $ PID 2: skin
///   PSHELL         2       1      1.               PID MID T
///   GRID           1              0.      0.      0.          ID CP(blank) X1 X2 X3
///   GRID*                  7                              0.              1.*7
///   *7             1.0000001                       large field when one does not fit 8
///   $ Mesh collector PID 1: block                  collector header
///   CHEXA          1       1       1       2       4       3       5       6+1
///   +1             8       7                       G7 G8 on the continuation
///   $ Mesh collector PID 2: skin
///   CQUAD4         2       2       1       3       4       2
///   (CPENTA EID PID G1..G6, CPYRAM EID PID G1..G5, CTETRA EID PID G1..G4, CTRIA3 ... G1..G3)
///   ENDDATA
///
/// - Ids (GRID, element, property) are 1..99,999,999: they fill an 8-character field and
///   nothing shifts (Gmsh 4.8.4 writes markers "+E%-6d", which outgrow field 10 at 7 digits).
/// - Continuation markers are '+' (small) or '*' (large) followed by the card id in base 36
///   (at most 6 characters for 99,999,999): unique per card, so a sorting Nastran can pair
///   them, and never longer than 8 characters.
/// - Reals: see io/bdf_fields.h. A GRID is small field when its 3 coordinates have an exact
///   text of <= 8 characters, else GRID* (16 characters), rounded only if 16 do not suffice:
///   relative error <= 5e-12 for 1e-9 <= |x| < 1e10, <= 5e-10 for any double.
/// - Elements are grouped by PID in ascending order (the mesh collectors), each group in
///   ascending element id; properties in ascending PID.
/// - The pyramid card is CPYRAM (MSC Nastran's name): Gmsh 4.8.4 reads only CPYRAM, meshio 5
///   reads CPYRAM and CPYRA (and writes CPYRA), meshcheck.py reads both. read_bdf reads both.
///
/// Source: paper §3.5, §5, §5.3, §5.4; house style §10 (no time or host in outputs).
/// Deviations: the paper keeps the material section at the end of the deck; MAT1 and the
/// properties come first here (Nastran does not care about the order of bulk data).
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "hexmesh/mesh.h"

namespace vtm::io {

/// One property card: the mesh collector of an analysis cell (PSOLID) or of an interface
/// (PSHELL). `comment` (e.g. the cell name) is written as "$ PID <id>: <comment>" above the
/// card and above the collector; control characters in it become blanks.
struct BdfProperty {
  std::uint32_t id = 0;
  std::string kind = "PSOLID";  // "PSOLID" or "PSHELL"
  std::string comment;
  friend bool operator==(const BdfProperty&, const BdfProperty&) = default;
};

/// MAT1 material card.
struct BdfMaterial {
  std::uint32_t id = 1;
  double young = 210000.;  // E
  double poisson = 0.3;    // NU
  friend bool operator==(const BdfMaterial&, const BdfMaterial&) = default;
};

struct BdfWriteOptions {
  BdfMaterial material{};          // every property refers to it (MID)
  double shell_thickness = 1.;     // T of every PSHELL
  std::string title;               // extra header comment line (e.g. the model), if not empty
};

/// Writes `mesh` as a complete bulk-data deck (layout above) to `file`, atomically: the deck
/// is written to `file` + ".tmp" in the same folder and renamed over `file`.
/// Pre (ContractError, nothing written): ids in 1..99,999,999; nodes and elements strictly
/// ascending by id; every element node is a node of the mesh; every element's PID is in
/// `properties` (unique ids), PSOLID for Hex8/Wedge6/Pyramid5/Tet4 and PSHELL for
/// Quad4/Tri3; coordinates, E, NU and T finite.
/// Post: read_bdf(file) gives back `mesh` (coordinates exactly as written, see above),
/// `properties` and the material. Same input -> byte-identical file.
/// Throws IoError naming the file if it cannot be written; `file` is then untouched.
/// Complexity: O(n log n); about 1 s per million hexes (100^3 block, 2-core machine).
/// The point as write_bdf stores it in a GRID card (each coordinate exact in 8 characters, or
/// the closest text of 16; read back correctly rounded): what a reader of mesh.bdf gets. The
/// self-check of `vtmesh mesh` checks these points, not the mesher's doubles (a hex whose
/// scaled Jacobian is 1e-13 may turn over in the last digit).
kernel::Vec3 as_written(kernel::Vec3 p);

void write_bdf(const std::filesystem::path& file, const hexmesh::Mesh& mesh,
               const std::vector<BdfProperty>& properties, const BdfWriteOptions& options = {});

/// A deck as read_bdf returns it.
struct BdfDeck {
  hexmesh::Mesh mesh;                        // nodes and elements sorted by id
  std::vector<BdfProperty> properties;       // PSOLID / PSHELL cards, sorted by id
  std::vector<BdfMaterial> materials;        // MAT1 cards, sorted by id
  std::map<std::string, std::size_t> skipped_cards;  // other cards: name -> count
};

/// Reads a bulk-data deck: small field, large field (NAME*), free field (commas) and mixed;
/// continuations with '+'/'*' markers or blank first field (markers are not matched by
/// name: a continuation belongs to the card above it); '$' comments, tabs, CRLF; reals as in
/// io/bdf_fields.h. Lines before BEGIN BULK (if there is one) and after ENDDATA are skipped.
/// Cards: GRID, CHEXA, CPENTA, CPYRAM/CPYRA, CTETRA, CQUAD4, CTRIA3, PSOLID, PSHELL, MAT1;
/// others are counted in skipped_cards. A blank element PID defaults to the EID (Nastran).
/// "$ PID <id>: <text>" comment lines give the properties' comments.
/// Throws InputError "read_bdf: '<file>' line <n>: <card> <id>: <cause>" for an unreadable
/// field (bad number, blank id), an id out of 1..4294967295, a continuation without a card,
/// a GRID with CP != 0 (coordinate systems are not applied), a higher-order element, a
/// duplicate GRID, element or property id (naming both lines) and an element that uses a
/// GRID the deck lacks. Throws IoError if the file cannot be opened or read.
BdfDeck read_bdf(const std::filesystem::path& file);

/// A problem read_bdf_lenient found on one card (or line).
struct BdfIssue {
  std::size_t line = 0;  // 1-based line of the card (or of the field at fault)
  std::string card;      // card name ("GRID", "CHEXA", ...), "" for a line without a card
  std::uint32_t id = 0;  // the card's id (field 1), 0 if it has none or it is unreadable
  std::string cause;     // read_bdf's message without the "read_bdf: '<file>' line <n>: " part
  friend bool operator==(const BdfIssue&, const BdfIssue&) = default;
};

/// What read_bdf_lenient returns: the deck as far as it could be read, and what it met.
struct BdfLenientDeck {
  /// As read_bdf's, except: duplicate GRID, element and property ids are all kept (sorted by
  /// id, stably: the first definition first) and elements may use GRIDs the deck lacks.
  BdfDeck deck;
  /// Cards that could not be read and were left out: an unreadable field, an id out of
  /// range, a continuation without a card, an INCLUDE (its file is not read).
  std::vector<BdfIssue> errors;
  /// Cards read with a caveat: a GRID with CP != 0 (its coordinates are taken as basic), a
  /// higher-order solid (its corner nodes are used, the midside nodes ignored).
  std::vector<BdfIssue> notes;
};

/// Reads a deck as read_bdf does, but reports instead of throwing for everything about the
/// deck's content (for `vtmesh check`, which reports duplicate and dangling ids itself).
/// Throws IoError if the file cannot be opened or read.
BdfLenientDeck read_bdf_lenient(const std::filesystem::path& file);

/// What splice_bdf changes (paper §5.3-§5.4).
struct BdfSplice {
  /// New and moved GRIDs, and the new elements of the re-meshed collectors. Every element's
  /// PID is in replaced_pids; its nodes are replacement nodes or GRIDs of the old deck.
  hexmesh::Mesh replacement;
  /// Collectors whose old elements are all dropped (re-meshed, new or deleted cells).
  std::set<std::uint32_t> replaced_pids;
  /// Property cards for PIDs of replaced_pids: a card of the old deck with the same id is
  /// replaced in place, others are added after the old property cards. They refer to
  /// material `material_id`; a PSHELL has thickness `shell_thickness`.
  std::vector<BdfProperty> properties;
  std::uint32_t material_id = 1;
  double shell_thickness = 1.;
  /// GRIDs to drop (deprecated nodes), besides those drop_unused_nodes finds.
  std::set<std::uint32_t> removed_nodes;
  /// Also drop the property card (and its "$ PID" comment) of every replaced PID that gets no
  /// element and no property card here: a deleted collector leaves no property behind.
  bool drop_emptied_properties = false;
  /// Also drop every GRID that an element of the old deck used and no element of the new
  /// deck uses. (Only the six element cards count as users: a deck with loads on such nodes
  /// needs false.)
  bool drop_unused_nodes = true;
};

struct BdfSpliceStats {
  std::size_t kept_elements = 0, removed_elements = 0, added_elements = 0;
  std::size_t kept_nodes = 0, updated_nodes = 0, added_nodes = 0, removed_nodes = 0;
  friend bool operator==(const BdfSpliceStats&, const BdfSpliceStats&) = default;
};

/// Streams `old_deck` into `new_deck` line by line (neither deck is loaded), in two passes:
/// the first collects ids and validates, the second writes.
///  - Lines that are not GRID, element or property cards (headers, executive and case
///    control, MAT1, loads, comments, everything after ENDDATA) are copied byte for byte.
///  - GRID: dropped if removed, rewritten if it is a replacement node (moved), else copied;
///    new replacement nodes follow the last GRID of the first run of GRIDs.
///  - Elements of PIDs not replaced are copied byte for byte. A replaced PID's new elements
///    take the place of its first old element; those of PIDs without old elements follow the
///    last element of the first run of elements, in ascending PID. Old "$ Mesh collector PID"
///    headers of replaced PIDs are rewritten.
///  - Property cards of `properties` replace the old card or follow the last property card.
/// Writes atomically like write_bdf; `new_deck` may be `old_deck`.
/// Pre (ContractError): replacement valid as for write_bdf (its element nodes may also be
/// GRIDs of the old deck); its elements' PIDs in replaced_pids; properties' ids in
/// replaced_pids; removed_nodes and replacement nodes disjoint.
/// Throws InputError naming old_deck (and the line) if it is unreadable as for read_bdf, a
/// kept element uses a removed GRID or has the id of a replacement element, a replacement
/// element uses a GRID the old deck lacks, a new collector has no property card in either
/// deck, or an id of the old deck exceeds 99,999,999. IoError if a file cannot be read or
/// written.
/// Complexity: O(old deck + replacement) time; memory O(replacement) plus 4 bit sets over
/// the id ranges (<= 12.5 MB each).
BdfSpliceStats splice_bdf(const std::filesystem::path& old_deck,
                          const std::filesystem::path& new_deck, const BdfSplice& splice);

}  // namespace vtm::io
