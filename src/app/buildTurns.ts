// Games on one page are built one at a time, each in a task of its own. Forty elements upgraded
// together would otherwise build in one task (the levels arrive as microtasks), and the host page
// would freeze for all of them; this way it stays responsive between any two.

let lastTurn: Promise<void> = Promise.resolve();

/** A task of its own: a message to ourselves, which hidden tabs do not throttle as they do timers. */
function nextTask(): Promise<void> {
  return new Promise((resolve) => {
    const channel = new MessageChannel();
    channel.port1.onmessage = () => {
      channel.port1.close();
      resolve();
    };
    channel.port2.postMessage(null);
  });
}

/**
 * Waits for the games before this one to be built, then for a new task; the function it gives
 * ends this game's turn (call it whether the build worked or not).
 */
export async function takeBuildTurn(): Promise<() => void> {
  const before = lastTurn;
  let end!: () => void;
  lastTurn = new Promise<void>((resolve) => {
    end = resolve;
  });
  await before;
  await nextTask();
  return end;
}
