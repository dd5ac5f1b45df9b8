#!/usr/bin/env node
// check-mcap.mjs FILE [--expect JSON]
// Reads an MCAP file with @mcap/core, a reader written apart from Petrel's:
// the indexed reader (summary, chunk and message indexes) when the file has a
// summary, else the stream reader (a file cut off by a crash). Prints one JSON
// line: schemas, channels (with their message counts), messages, time_ordered
// (log times nondecreasing as the reader yields them), start_ns, end_ns (as
// decimal strings: nanoseconds do not fit a double), indexed.
// --decode: also decodes every message with its schema's IDL (OMG IDL parsed
// by @foxglove/omgidl-parser, CDR read by @foxglove/omgidl-serialization, as
// Foxglove does) and adds decoded, decode_errors and first (the first decoded
// message per topic) to the line.
// --expect: a JSON object with any of those keys (channels: a list of partial
// channels matched by topic; topics: {topic: count}); exits 1 naming every
// mismatch.
import { open, readFile } from "node:fs/promises";
import { McapIndexedReader, McapStreamReader } from "@mcap/core";
import { decompress as zstdDecompress } from "fzstd";
import lz4 from "lz4js";
import { parseIDL } from "@foxglove/omgidl-parser";
import { MessageReader } from "@foxglove/omgidl-serialization";

const decompressHandlers = {
  zstd: (buffer, size) => zstdDecompress(buffer, new Uint8Array(Number(size))),
  lz4: (buffer, size) => Uint8Array.from(lz4.decompress(buffer, Number(size))),
};

function usage(message) {
  console.error(`check-mcap: ${message}\nusage: check-mcap.mjs FILE [--expect JSON]`);
  process.exit(2);
}

const args = process.argv.slice(2);
let file;
let expect;
let decode = false;
for (let i = 0; i < args.length; ++i) {
  if (args[i] === "--decode") {
    decode = true;
  } else if (args[i] === "--expect") {
    if (i + 1 >= args.length) usage("--expect needs a JSON object");
    try {
      expect = JSON.parse(args[++i]);
    } catch (e) {
      usage(`--expect is not JSON: ${e.message}`);
    }
  } else if (file === undefined) {
    file = args[i];
  } else {
    usage(`unexpected argument ${args[i]}`);
  }
}
if (file === undefined) usage("no FILE");

// Counts what the reader yields, in the order it yields it.
class Tally {
  constructor() {
    this.count = 0;
    this.perChannel = new Map();
    this.ordered = true;
    this.last = undefined;
    this.start = undefined;
    this.end = undefined;
  }
  add(message) {
    if (this.decoder) this.decoder(message);
    const t = message.logTime;
    if (this.last !== undefined && t < this.last) this.ordered = false;
    this.last = t;
    if (this.start === undefined || t < this.start) this.start = t;
    if (this.end === undefined || t > this.end) this.end = t;
    ++this.count;
    this.perChannel.set(message.channelId, (this.perChannel.get(message.channelId) ?? 0) + 1);
  }
}

// Decodes messages with their channel's schema: counts them, keeps the
// first few errors and the first message of each topic.
class Decoder {
  constructor(schemas, channels) {
    this.schemas = schemas;
    this.channels = channels;
    this.readers = new Map();  // schema id -> MessageReader
    this.decoded = 0;
    this.errors = [];
    this.first = {};
  }
  decode(message) {
    const channel = this.channels.get(message.channelId);
    try {
      const schema = this.schemas.get(channel.schemaId);
      if (schema.encoding !== "omgidl" || channel.messageEncoding !== "cdr") {
        throw new Error(`schema ${schema.encoding}, messages ${channel.messageEncoding}`);
      }
      let reader = this.readers.get(schema.id);
      if (!reader) {
        const text = new TextDecoder().decode(schema.data);
        reader = new MessageReader(schema.name, parseIDL(text));
        this.readers.set(schema.id, reader);
      }
      const value = reader.readMessage(message.data);
      ++this.decoded;
      if (!(channel.topic in this.first)) {
        this.first[channel.topic] = JSON.parse(
          JSON.stringify(value, (k, v) => (typeof v === "bigint" ? String(v) : v)));
      }
    } catch (e) {
      if (this.errors.length < 5) this.errors.push(`${channel?.topic}: ${e.message}`);
    }
  }
}

async function readIndexed(path) {
  const handle = await open(path, "r");
  try {
    const readable = {
      size: async () => BigInt((await handle.stat()).size),
      read: async (offset, size) => {
        const buffer = new Uint8Array(Number(size));
        const { bytesRead } = await handle.read(buffer, 0, Number(size), Number(offset));
        if (bytesRead !== Number(size)) throw new Error(`short read at ${offset}`);
        return buffer;
      },
    };
    const reader = await McapIndexedReader.Initialize({ readable, decompressHandlers });
    const tally = new Tally();
    if (decode) {
      tally.decoding = new Decoder(reader.schemasById, reader.channelsById);
      tally.decoder = (m) => tally.decoding.decode(m);
    }
    for await (const message of reader.readMessages()) tally.add(message);
    return { schemas: reader.schemasById, channels: reader.channelsById, tally };
  } finally {
    await handle.close();
  }
}

async function readStream(path) {
  const reader = new McapStreamReader({ decompressHandlers });
  reader.append(await readFile(path));
  const schemas = new Map();
  const channels = new Map();
  const tally = new Tally();
  if (decode) {
    tally.decoding = new Decoder(schemas, channels);
    tally.decoder = (m) => tally.decoding.decode(m);
  }
  for (let record; (record = reader.nextRecord()); ) {
    if (record.type === "Schema") schemas.set(record.id, record);
    else if (record.type === "Channel") channels.set(record.id, record);
    else if (record.type === "Message") tally.add(record);
  }
  return { schemas, channels, tally };
}

let result;
let indexed = true;
try {
  result = await readIndexed(file);
} catch (indexedError) {
  indexed = false;
  try {
    result = await readStream(file);
  } catch (streamError) {
    console.error(`check-mcap: ${file}: indexed reader: ${indexedError.message}`);
    console.error(`check-mcap: ${file}: stream reader: ${streamError.message}`);
    process.exit(1);
  }
}

const { schemas, channels, tally } = result;
const summary = {
  schemas: [...schemas.values()].map((s) => ({ name: s.name, encoding: s.encoding })),
  channels: [...channels.values()].map((c) => ({
    topic: c.topic,
    message_encoding: c.messageEncoding,
    schema: schemas.get(c.schemaId)?.name ?? "",
    metadata: Object.fromEntries(c.metadata),
    messages: tally.perChannel.get(c.id) ?? 0,
  })),
  messages: tally.count,
  time_ordered: tally.ordered,
  start_ns: String(tally.start ?? 0n),
  end_ns: String(tally.end ?? 0n),
  indexed,
};
if (tally.decoding) {
  summary.decoded = tally.decoding.decoded;
  summary.decode_errors = tally.decoding.errors;
  summary.first = tally.decoding.first;
}
console.log(JSON.stringify(summary));

if (expect === undefined) process.exit(0);
const mismatches = [];
const same = (a, b) => JSON.stringify(a) === JSON.stringify(b);
for (const [key, want] of Object.entries(expect)) {
  if (key === "channels") {
    for (const partial of want) {
      const got = summary.channels.find((c) => c.topic === partial.topic);
      if (!got) {
        mismatches.push(`channel ${partial.topic}: missing`);
        continue;
      }
      for (const [k, v] of Object.entries(partial)) {
        if (!same(got[k], v)) {
          mismatches.push(`channel ${partial.topic}: ${k} is ${JSON.stringify(got[k])}, expected ${JSON.stringify(v)}`);
        }
      }
    }
  } else if (key === "topics") {
    for (const [topic, count] of Object.entries(want)) {
      const got = summary.channels.find((c) => c.topic === topic);
      if ((got?.messages ?? "missing") !== count) {
        mismatches.push(`topic ${topic}: ${got ? got.messages : "missing"} messages, expected ${count}`);
      }
    }
  } else if (key === "schemas") {
    const order = (list) => [...list].map((s) => JSON.stringify(s)).sort();
    if (!same(order(summary.schemas), order(want))) {
      mismatches.push(`schemas are ${JSON.stringify(summary.schemas)}, expected ${JSON.stringify(want)}`);
    }
  } else if (!(key in summary)) {
    mismatches.push(`unknown key ${key} in --expect`);
  } else {
    const got = summary[key];
    const equal = key.endsWith("_ns") ? String(got) === String(want) : same(got, want);
    if (!equal) mismatches.push(`${key} is ${JSON.stringify(got)}, expected ${JSON.stringify(want)}`);
  }
}
for (const m of mismatches) console.error(`check-mcap: ${file}: ${m}`);
process.exit(mismatches.length > 0 ? 1 : 0);
