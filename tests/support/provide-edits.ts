// The figure's edits (model/intent.ts) come as a chunk with the keys' handles (view/late-edits.ts);
// the Node tests drive controllers directly, so they provide the module itself, as the one-file element does.
import * as edits from '../../src/model/intent.ts';
import { provideEdits } from '../../src/view/late-edits.ts';

provideEdits(edits);
