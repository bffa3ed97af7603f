import '../view/figure.css';
import './demo.css';
import { download, plotToPng, serializePlot } from '../view/export';
import { mountFigure } from '../view/figure';
import { parseState, serializeState } from './parse';
import { PRESETS } from './presets';
import { mountShareDialog } from './share';
import type { AppState } from './state';

/** The lecture demo: the figure with every panel, the state mirrored in the URL. */
const host = document.querySelector<HTMLElement>('#demo')!;
const actions = document.querySelector<HTMLElement>('.demo-actions')!;
const params = new URLSearchParams(location.search);
const { state, errors } = parseState((name) => params.get(name));

function syncUrl(s: AppState): void {
  history.replaceState(null, '', `${location.pathname}?${serializeState(s)}`);
}

const figure = mountFigure(host, state, {
  panels: ['toolbar', 'steps', 'table'],
  editable: true,
  onChange: syncUrl,
});
figure.showErrors(errors);

function button(text: string, title: string, on: () => void): HTMLButtonElement {
  const b = document.createElement('button');
  b.type = 'button';
  b.textContent = text;
  b.title = title;
  b.addEventListener('click', on);
  return b;
}

// Presets
const presetLabel = document.createElement('label');
presetLabel.textContent = 'Preset';
const presets = document.createElement('select');
presets.dataset.control = 'preset';
const placeholder = document.createElement('option');
placeholder.value = '';
placeholder.textContent = 'Choose…';
presets.append(placeholder);
for (const p of PRESETS) {
  const o = document.createElement('option');
  o.value = p.id;
  o.textContent = p.label;
  presets.append(o);
}
presets.addEventListener('change', () => {
  const preset = PRESETS.find((p) => p.id === presets.value);
  if (!preset) return;
  figure.setState(preset.state);
  figure.showErrors([]);
  syncUrl(preset.state);
});
presetLabel.append(presets);

// Theme: follows prefers-color-scheme until the user picks one.
const dark = matchMedia('(prefers-color-scheme: dark)');
const themeButton = button('', 'Switch between light and dark', () => {
  const current = document.documentElement.dataset.theme ?? (dark.matches ? 'dark' : 'light');
  setTheme(current === 'dark' ? 'light' : 'dark');
});
themeButton.dataset.control = 'theme';
function setTheme(theme: 'light' | 'dark'): void {
  document.documentElement.dataset.theme = theme;
  figure.root.dataset.theme = theme;
  labelTheme();
}
function labelTheme(): void {
  const current = document.documentElement.dataset.theme ?? (dark.matches ? 'dark' : 'light');
  themeButton.textContent = current === 'dark' ? '☀ Light' : '☾ Dark';
}
dark.addEventListener('change', labelTheme);
labelTheme();

// Presenter mode: fullscreen where allowed, the figure alone and larger.
const presenter = button('Present', 'Presenter mode (fullscreen)', () => {
  const on = !document.documentElement.classList.contains('presenting');
  document.documentElement.classList.toggle('presenting', on);
  presenter.setAttribute('aria-pressed', String(on));
  if (on && document.documentElement.requestFullscreen) document.documentElement.requestFullscreen().catch(() => undefined);
  if (!on && document.fullscreenElement) document.exitFullscreen().catch(() => undefined);
  figure.resize();
});
presenter.setAttribute('aria-pressed', 'false');
document.addEventListener('fullscreenchange', () => {
  if (!document.fullscreenElement && document.documentElement.classList.contains('presenting')) {
    document.documentElement.classList.remove('presenting');
    presenter.setAttribute('aria-pressed', 'false');
    figure.resize();
  }
});

// Export
const exportSvg = button('⤓ SVG', 'Download the plot as SVG', () => {
  download(document, 'spline-lookup.svg', new Blob([serializePlot(figure.plot)], { type: 'image/svg+xml' }));
});
const exportPng = button('⤓ PNG', 'Download the plot as PNG', () => {
  plotToPng(figure.plot)
    .then((blob) => download(document, 'spline-lookup.png', blob))
    .catch((e: unknown) => figure.showErrors([{ param: 'export', message: `export: ${String(e)}` }]));
});
exportSvg.dataset.control = 'export-svg';
exportPng.dataset.control = 'export-png';
actions.append(presetLabel, themeButton, presenter, exportSvg, exportPng);
mountShareDialog(actions, () => figure.getState());

// Keys pressed with nothing focused go to the figure (Ctrl+Z, ←/→, Space, ?).
document.addEventListener('keydown', (e) => {
  if (e.target === document.body || e.target === document.documentElement) figure.handleKey(e);
});
