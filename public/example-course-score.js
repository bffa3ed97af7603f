// The course page's own script: a running score from the exercise figure's events.
// `spline-answer` comes with every checked field, `spline-exercise-complete` once every exercise is done.
const figure = document.querySelector('#exercise-7');
const line = document.querySelector('[data-course-score]');
let checked = 0;
let right = 0;

figure?.addEventListener('spline-answer', (event) => {
  const { exercise, field, verdict } = event.detail;
  checked += 1;
  if (verdict === 'correct') right += 1;
  line.textContent = `Checked ${checked} answers, ${right} right. Last: exercise ${exercise + 1}, ${field} ${verdict}.`;
});

figure?.addEventListener('spline-exercise-complete', (event) => {
  const { score, total } = event.detail;
  line.textContent = `All done: ${score} of ${total} exercises without a reveal. (${checked} answers checked, ${right} right.)`;
});
