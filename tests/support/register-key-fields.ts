// The reader of a key's own fields (`2:2~constant`) registers itself as it loads: the pages load it with
// the address's reader or with the schemes; the Node tests parse keys directly, so they load it as those do.
import '../../src/model/key-fields-reader.ts';
