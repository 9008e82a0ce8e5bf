// Stands in for uPlot in node: a chart that keeps what it was given.
export default class UPlotStub {
  constructor(options, data) {
    this.options = options;
    this.data = data;
  }
  setSize() {}
  redraw() {}
  destroy() {}
}
