// What the element loads for keys with fields of their own (embed/parts.ts): the reader, which registers
// itself as it loads. A module of its own, so the reader, which the key edits' chunk imports too, needs
// no module object of its own (the bundler's runtime, a chunk of its own, would come with it).
import './key-fields-reader.ts';
