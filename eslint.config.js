import tseslint from 'typescript-eslint';

// No user-supplied string may reach HTML parsing or code evaluation (issue 7): the figure is
// built with createElement/textContent only.
const noHtmlSinks = [
  { selector: "AssignmentExpression[left.property.name='innerHTML']", message: 'Do not assign innerHTML: build nodes with createElement and textContent.' },
  { selector: "AssignmentExpression[left.property.value='innerHTML']", message: 'Do not assign innerHTML: build nodes with createElement and textContent.' },
  { selector: "AssignmentExpression[left.property.name='outerHTML']", message: 'Do not assign outerHTML.' },
  { selector: "AssignmentExpression[left.property.value='outerHTML']", message: 'Do not assign outerHTML.' },
  { selector: "AssignmentExpression[left.property.name='srcdoc']", message: 'Do not assign srcdoc: it is parsed as HTML.' },
  { selector: "CallExpression[callee.property.name='parseFromString']", message: 'Do not parse HTML strings (DOMParser).' },
  { selector: "CallExpression[callee.property.name='setHTMLUnsafe']", message: 'Do not parse HTML strings.' },
  // no-implied-eval only knows declared globals; in TS files setTimeout is not one, so say it here too.
  {
    selector: "CallExpression[callee.name=/^set(Timeout|Interval)$/][arguments.0.type=/^(Literal|TemplateLiteral|BinaryExpression)$/]",
    message: 'Do not pass a string to setTimeout/setInterval: it is evaluated as code (no-implied-eval).',
  },
  { selector: "CallExpression[callee.property.name='insertAdjacentHTML']", message: 'Do not use insertAdjacentHTML.' },
  { selector: "CallExpression[callee.property.name='createContextualFragment']", message: 'Do not parse HTML strings.' },
  { selector: "CallExpression[callee.property.name='write'][callee.object.name='document']", message: 'Do not use document.write.' },
  { selector: "CallExpression[callee.property.name='setAttribute'][arguments.0.value=/^on/i]", message: 'No inline event handlers: use addEventListener.' },
  { selector: "CallExpression[callee.property.name='setAttribute'][arguments.0.value='style']", message: 'style attributes break under a strict CSP: use classes or el.style.setProperty.' },
];

export default tseslint.config(
  { ignores: ['dist/', 'lib/', 'node_modules/', 'tests/screenshots/', 'coverage/'] },
  ...tseslint.configs.recommended,
  {
    rules: {
      'no-eval': 'error',
      'no-implied-eval': 'error',
      'no-new-func': 'error',
      'no-script-url': 'error',
      'no-restricted-syntax': ['error', ...noHtmlSinks],
      '@typescript-eslint/no-unused-vars': ['error', { argsIgnorePattern: '^_', varsIgnorePattern: '^_' }],
    },
  },
  // Text a person reads or hears is never "[object Object]": a value in a template or String()
  // must be a string or a number (the arm's desc once read "[object Object]: 0 degrees").
  // These rules need types: tsconfig.json covers src/ and tests/; the probe file that
  // tests/tooling/lint-rules.test.ts lints as text exists on no disk, so it gets the default project.
  {
    files: ['src/**/*.ts', 'tests/**/*.ts'],
    languageOptions: {
      parserOptions: { projectService: { allowDefaultProject: ['src/view/lint-probe.ts'] }, tsconfigRootDir: import.meta.dirname },
    },
    rules: {
      '@typescript-eslint/restrict-template-expressions': ['error', { allowNumber: true }],
      '@typescript-eslint/no-base-to-string': 'error',
    },
  },
);
