// Incremental polling: after a first full read, each poll passes the last
// answer's `cursor` back as `updated_after` and gets only what changed
// (docs/service.md, "Incremental polling"). Polls faster while anything
// runs and pauses while the page is hidden.

export class Poller {
  // fetchChanges(cursor) -> {cursor, ...}; onChanges(answer); isActive() says
  // whether something is still running.
  constructor({ fetchChanges, onChanges, isActive, onError, fastMs = 1000, slowMs = 5000 }) {
    Object.assign(this, { fetchChanges, onChanges, isActive, onError, fastMs, slowMs });
    this.cursor = null;
    this.timer = null;
    this.stopped = true;
    document.addEventListener('visibilitychange', () => {
      if (!document.hidden && !this.stopped && this.cursor !== null) this.schedule(0);
    });
  }

  start(cursor) {
    this.cursor = cursor;
    this.stopped = false;
    this.schedule(this.isActive() ? this.fastMs : this.slowMs);
  }

  stop() {
    this.stopped = true;
    clearTimeout(this.timer);
  }

  schedule(ms) {
    clearTimeout(this.timer);
    this.timer = setTimeout(() => this.tick(), ms);
  }

  async tick() {
    if (this.stopped || document.hidden) return;
    try {
      const answer = await this.fetchChanges(this.cursor);
      if (answer?.cursor !== undefined && answer.cursor !== null) this.cursor = answer.cursor;
      this.onChanges(answer);
    } catch (e) {
      this.onError?.(e);
    }
    if (!this.stopped) this.schedule(this.isActive() ? this.fastMs : this.slowMs);
  }
}
