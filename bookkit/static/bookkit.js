// The theme makes every scrollable code block and output focusable (tabindex 0) when the
// page loads and when the window is resized. A block inside a solution that opens later
// only becomes scrollable then: after a reader opens or closes a collapsed block, ask the
// theme to look again (its resize handler), so the block can be scrolled with the keyboard.
document.addEventListener("click", (event) => {
  if (event.target.closest(".toggle-button, .admonition-title, summary")) {
    setTimeout(() => window.dispatchEvent(new Event("resize")), 0);
  }
});
