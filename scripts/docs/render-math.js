// Renders the equations of one page with KaTeX, for hooks.py: reads a JSON
// list of [tex, display] from stdin, writes the list of their HTML to stdout.
// An equation KaTeX cannot read fails the build, naming it.
const katex = require("katex");

let input = "";
process.stdin.on("data", (chunk) => (input += chunk));
process.stdin.on("end", () => {
  const rendered = JSON.parse(input).map(([tex, display]) => {
    try {
      return katex.renderToString(tex, { displayMode: display, throwOnError: true, output: "html" });
    } catch (error) {
      process.stderr.write(`cannot render ${JSON.stringify(tex)}: ${error.message}\n`);
      process.exit(1);
    }
  });
  process.stdout.write(JSON.stringify(rendered));
});
