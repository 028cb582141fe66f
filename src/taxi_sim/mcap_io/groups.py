"""One channel per kind of component: ``/strut/<name>`` topics written as fields of one ``/struts`` message.

A run's logical topics are one per component (``/strut/nose``,
``/wheel/main-left-1-outer``); in the file, the topics ``/<kind>/<name>`` of
one kind are one channel ``/<kind>s`` whose message (``taxi_sim.Struts``) has
one field per component, named after it as a protobuf identifier, holding that
component's message (``taxi_sim.Strut``, the same fields as the logical topic).
Foxglove's message path of a value is then ``/struts.nose.force_N``. One
message per sample instead of one per component: 4 Message Index entries
(16 bytes each) and record headers (31 bytes) per sample instead of 23.

The channel's metadata ``topics`` (JSON: ``[[field, logical topic], ...]`` in
field-number order) names the component of each field exactly (with its
hyphens), so the reader splits the message back into the logical topics
without guessing. Two names that give the same identifier
(``main-left-1``, ``main_left_1``) get ``_2``, ``_3`` ... after the later ones,
in component order: no two components share a field.
"""

from __future__ import annotations

import json
import re
from collections.abc import Mapping

from . import protobuf as pb
from .columns import FIELD_TYPES, check_fields, schema_names

__all__ = ["MEMBERS_KEY", "GroupWriting", "channel_of", "file_channels", "identifiers", "members_of", "split"]

#: Channel metadata key of a grouped channel: JSON ``[[field, logical topic], ...]``.
MEMBERS_KEY = "topics"

_NOT_IDENT = re.compile(r"[^0-9A-Za-z_]+")


def identifiers(names) -> list[str]:
    """Protobuf field identifiers of component names, in order, all distinct.

    Each run of characters other than ASCII letters, digits and ``_`` becomes
    one ``_``; a name that then starts with a digit (or is empty) gets ``c_``
    in front. A name whose identifier an earlier name has already taken (or
    that another name gives as it is) gets the first free ``_2``, ``_3`` ....

    >>> identifiers(["nose", "main-left-1", "main_left_1", "2nd"])
    ['nose', 'main_left_1', 'main_left_1_2', 'c_2nd']
    """
    base = []
    for name in names:
        ident = _NOT_IDENT.sub("_", str(name))
        base.append(ident if ident[:1].isalpha() or ident[:1] == "_" else "c_" + ident)
    taken, out = set(), []
    plain = set(base)
    for ident in base:
        if ident in taken:
            n = 2
            while f"{ident}_{n}" in taken or f"{ident}_{n}" in plain:
                n += 1
            ident = f"{ident}_{n}"
        taken.add(ident)
        out.append(ident)
    return out


def channel_of(topic: str) -> str:
    """The file channel of a logical topic: ``/<kind>s`` for ``/<kind>/<name>``, else the topic itself."""
    parts = topic.split("/")
    if len(parts) == 3 and not parts[0] and parts[1] and parts[2]:
        return f"/{parts[1]}s"
    return topic


def file_channels(topics: Mapping[str, Mapping[str, str]]) -> dict[str, list[str]]:
    """File channel -> the logical topics it holds, in order (a channel of one topic holds that topic).

    The topics ``/<kind>/<name>`` of one kind with the same fields go to
    ``/<kind>s``; any other topic is its own channel.

    Raises
    ------
    ValueError
        Topics of one kind with different fields, or a grouped channel's name taken by a topic.
    """
    out: dict[str, list[str]] = {}
    for topic, fields in topics.items():
        channel = channel_of(topic)
        if channel != topic:
            members = out.setdefault(channel, [])
            if members and list(topics[members[0]]) != list(fields):
                raise ValueError(f"topics {members[0]!r} and {topic!r} are of one kind but have different "
                                 "fields; one channel holds components of the same fields")
            members.append(topic)
        else:
            out.setdefault(topic, []).append(topic)
    for channel, members in out.items():
        if channel in topics and members != [channel]:
            other = next(m for m in members if m != channel)
            raise ValueError(f"topic {channel!r} has the name of the channel of the {other!r} topics")
    return out


class GroupWriting:
    """:class:`~taxi_sim.mcap_io.McapWriter`'s grouped channels (see the module notes)."""

    def add_group(self, topic: str, members: Mapping[str, Mapping[str, str]], *, title: str | None = None,
                  descriptions: Mapping[str, str] | None = None) -> None:
        """Declare a channel holding the logical topics ``members`` as fields of one message.

        Parameters
        ----------
        topic : str
            The channel, e.g. ``"/struts"``; its message type is named after it
            (``taxi_sim.Struts``), the members' after their first segment (``taxi_sim.Strut``).
        members : mapping of str to mapping
            Logical topic (``"/strut/nose"``) -> its fields, the same fields for every
            member (see :meth:`add_topic`). The message has one field per member, named
            from the topic's last segment (:func:`identifiers`), in this order.
        title : str, optional
            Stored in the channel's metadata (``title``).
        descriptions : mapping of str to str, optional
            Member field name -> description, the member type's field comments.

        Write with :meth:`write_group` (or :meth:`write_many` with the columns named ``member.field``).
        """
        self._check_open()
        if not members:
            raise ValueError(f"group {topic!r} needs at least one member topic")
        if topic in self._topics:
            raise ValueError(f"topic {topic!r} is already declared")
        first = list(members.values())[0]
        check_fields(topic, first, descriptions, FIELD_TYPES)
        if "string" in first.values():
            raise ValueError(f"group {topic!r}: its members' fields must be numbers, integers or booleans "
                             "(a fixed layout), not strings")
        for member, fields in members.items():
            if list(fields) != list(first) or any(fields[k] != first[k] for k in first):
                raise ValueError(f"group {topic!r}: topic {member!r} has other fields than {next(iter(members))!r}")
        idents = identifiers([m.rstrip("/").rpartition("/")[2] for m in members])
        member_type = schema_names(next(iter(members)))[0]
        short, long = schema_names(topic)
        if member_type in (short, long):
            raise ValueError(f"group {topic!r}: its message type would have its members' name {member_type!r}")
        nested = ((member_type, dict(first), {k: str(v) for k, v in (descriptions or {}).items()}),)
        schema_id = self._schema_id({i: "." + member_type for i in idents},
                                    dict(zip(idents, members)), short, long, nested)
        metadata = {"title": str(title)} if title else {}
        metadata[MEMBERS_KEY] = json.dumps([[i, m] for i, m in zip(idents, members)])
        names = tuple(f"{i}.{f}" for i in idents for f in first)
        types = tuple(first[f] for _ in idents for f in first)
        spec = tuple((i, tuple((f, pb.PROTO_TYPE[first[f]]) for f in first)) for i in idents)
        self._declare(topic, schema_id, metadata, names, types, spec)
        self._groups[topic] = tuple(zip(idents, members))

    def write_group(self, topic: str, times, members: Mapping[str, Mapping]) -> None:
        """Write many messages of a grouped channel: ``members`` is logical topic -> columns, as :meth:`write_many`."""
        try:
            group = self._groups[topic]
        except KeyError:
            raise ValueError(f"{topic!r} is not a declared group (add_group first)") from None
        if members.keys() != {m for _, m in group}:
            raise ValueError(f"group {topic!r}: columns for {sorted(members)}, its topics are "
                             f"{sorted(m for _, m in group)}")
        flat = {f"{i}.{f}": a for i, m in group for f, a in members[m].items()}
        self.write_many(topic, times, flat)


def members_of(metadata: Mapping[str, str], fields) -> list[tuple[str, str]] | None:
    """(field, logical topic) of a grouped channel from its metadata; None for a channel of one topic.

    ``fields``: the channel's decoded columns (``member.field``). Raises ValueError when the record
    is not a list of distinct [field, topic] pairs naming fields of the message.
    """
    text = metadata.get(MEMBERS_KEY)
    if text is None:
        return None
    try:
        pairs = json.loads(text)
    except ValueError:
        pairs = None
    if not (isinstance(pairs, list) and pairs and all(
            isinstance(p, list) and len(p) == 2 and all(isinstance(x, str) and x for x in p) for p in pairs)):
        raise ValueError(f"its metadata {MEMBERS_KEY!r} is not a list of [field, topic] pairs: {text[:80]!r}")
    heads = {f.partition(".")[0] for f in fields}
    for field, topic in pairs:
        if field not in heads:
            raise ValueError(f"its metadata {MEMBERS_KEY!r} names field {field!r}, which its messages do not have")
    if len({f for f, _ in pairs}) != len(pairs) or len({t for _, t in pairs}) != len(pairs):
        raise ValueError(f"its metadata {MEMBERS_KEY!r} names a field or a topic twice")
    return [(f, t) for f, t in pairs]


def split(dec, metadata: Mapping[str, str]) -> list:
    """(logical topic, (ns, columns, schema)) of a decoded channel (a :class:`.decode.ChannelDecoder`):
    the channel itself, or the topics its message groups (``/struts`` -> ``/strut/nose``, ...), each
    with its fields and its message type. Raises ValueError when the grouping metadata is wrong."""
    ns, cols = dec.result()
    schema = dec.describe()
    members = members_of(metadata, schema["fields"])
    if members is None:
        return [(dec.topic, (ns, cols, schema))]
    out = []
    for ident, topic in members:
        prefix = ident + "."
        fields = {k[len(prefix):]: v for k, v in schema["fields"].items() if k.startswith(prefix)}
        if ident not in dec.nested_types:
            raise ValueError(f"field {ident!r} of its message is not a message of fields")
        part = {k[len(prefix):]: v for k, v in cols.items() if k.startswith(prefix)}
        out.append((topic, (ns, part, {"name": dec.nested_types[ident], "encoding": dec.encoding,
                                       "fields": fields})))
    return out
