/**
 * Export the plot as a standalone SVG or PNG. CSS classes do not travel with the file, so the
 * computed paint of every element is written onto the copy as presentation attributes, at
 * export time only (the live page keeps its stylesheet and the strict CSP).
 */
const PROPS = [
  'fill', 'fill-opacity', 'stroke', 'stroke-width', 'stroke-dasharray', 'stroke-opacity', 'stroke-linecap',
  'stroke-linejoin', 'opacity', 'font-size', 'font-family', 'font-weight', 'font-style', 'paint-order', 'display',
] as const;

export function serializePlot(svg: SVGSVGElement): string {
  const copy = svg.cloneNode(true) as SVGSVGElement;
  const originals = [svg, ...Array.from(svg.querySelectorAll('*'))];
  const copies = [copy, ...Array.from(copy.querySelectorAll('*'))];
  const win = svg.ownerDocument.defaultView ?? window;
  originals.forEach((el, i) => {
    const target = copies[i];
    if (!target) return;
    const cs = win.getComputedStyle(el);
    for (const p of PROPS) {
      const v = cs.getPropertyValue(p);
      if (v) target.setAttribute(p, v);
    }
    target.removeAttribute('class');
  });
  copy.setAttribute('xmlns', 'http://www.w3.org/2000/svg');
  copy.removeAttribute('role');
  copy.removeAttribute('aria-labelledby');
  return '<?xml version="1.0" encoding="UTF-8"?>\n' + new XMLSerializer().serializeToString(copy);
}

export function svgDataUrl(text: string): string {
  return 'data:image/svg+xml;charset=utf-8,' + encodeURIComponent(text);
}

/** The plot as a PNG blob at `scale`× its CSS size (crisp on slides). */
export function plotToPng(svg: SVGSVGElement, scale = 2): Promise<Blob> {
  const text = serializePlot(svg);
  const width = Number(svg.getAttribute('width'));
  const height = Number(svg.getAttribute('height'));
  return new Promise((resolve, reject) => {
    const img = new Image();
    img.onload = () => {
      const canvas = document.createElement('canvas');
      canvas.width = Math.round(width * scale);
      canvas.height = Math.round(height * scale);
      const ctx = canvas.getContext('2d');
      if (!ctx) return reject(new Error('no 2D canvas'));
      ctx.scale(scale, scale);
      ctx.drawImage(img, 0, 0, width, height);
      canvas.toBlob((b) => (b ? resolve(b) : reject(new Error('PNG encoding failed'))), 'image/png');
    };
    img.onerror = () => reject(new Error('the SVG could not be rasterised'));
    img.src = svgDataUrl(text);
  });
}

/** Offer a file to the user; the object URL is revoked once the download has started. */
export function download(doc: Document, name: string, data: Blob): void {
  const a = doc.createElement('a');
  a.href = URL.createObjectURL(data);
  a.download = name;
  doc.body.append(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(a.href), 1000);
}
