/**
 * Something wrong with one input, in words a person can act on: which parameter (URL parameter,
 * element attribute, table cell, export) and a message that starts with its name, e.g.
 * "keys: key 1 ("2:"): the value after ":" is missing".
 */
export interface Problem<P extends string = string> {
  readonly param: P;
  readonly message: string;
}
