// Plots in SVG: an element factory for one <svg>, shared by the views' plots.
const NS = 'http://www.w3.org/2000/svg';

// Clears `svg`, sets its viewBox to width × height, and returns el(name, attributes, text):
// a new child element of `svg`.
export function svgCanvas(svg, width, height) {
  svg.replaceChildren();
  svg.setAttribute('viewBox', `0 0 ${width} ${height}`);
  return (name, attrs, text) => {
    const e = document.createElementNS(NS, name);
    for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, v);
    if (text !== undefined) e.textContent = text;
    svg.append(e);
    return e;
  };
}
