package io.github.cnl.core;

import io.github.cnl.core.model.AffineModelUpdate;
import io.github.cnl.core.model.ArtificialSpread;
import java.io.IOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.Collection;
import java.util.Collections;
import java.util.List;
import java.util.concurrent.atomic.AtomicReference;
import java.util.function.Consumer;
import java.util.function.Supplier;

/**
 * A context learner with cooperative neighbourhood learning: it learns a function of n perceptions
 * to m outputs from exogenous learning situations (docs/SPECIFICATION.md §2-8; the paper's §2.3-3.4),
 * through an AMAS of context agents that it holds and does not expose: a user learns, predicts,
 * exploits, observes and saves, and can neither run a cycle nor add an agent nor draw from the
 * learner's random generator.
 *
 * <p>Each {@link #learn} is one AMAS cycle that activates only the contexts the situation concerns:
 * the valid ones and the neighbourhood, found through a spatial index. Step 1 (perceive, scales,
 * full uselessness pass when a span doubles) runs when the cycle begins; the agents judge
 * themselves and apply the bad-prediction and uselessness rules in their own hooks (step 2-3); the
 * best context, the unproductive situation (extension or creation) and cooperative neighbourhood
 * learning (step 4-6) run when it ends; creations and destructions take effect at
 * the end of the cycle.
 *
 * <pre>{@code
 * ContextLearner learner = new ContextLearner(LearnerConfig.builder().perceptions(2).seed(7).build());
 * learner.learn(new double[] {0.1, 0.2}, 3.0);
 * double y = learner.predict(new double[] {0.1, 0.2});
 * }</pre>
 *
 * <p>With m &gt; 1 outputs ({@link LearnerConfig#outputs()}, docs/SPECIFICATION.md §8) every context has one box, one
 * confidence and one affine function per output, and the rules read: a context's prediction is good
 * when every output is within its own error margin, so one output that misses makes it bad; where
 * the rules compare errors (the best context among equally confident ones), the error of a
 * prediction is the largest ratio {@code error_k / margin_k} over the outputs (with one output, the
 * error itself, which orders the same way); extension needs a model good on every output, and a new
 * context copies the model of the closest surviving neighbour good on every output, else the
 * constants O; an endogenous situation is kept only when every output is within its own prediction
 * neighbourhood radius {@code k_N * span_O,k * rho} of the best context's last prediction. The
 * single-output calls ({@link #learn(double[], double)}, {@link #predict(double[])}) are the m = 1
 * case and refuse a learner of several outputs.
 *
 * <pre>{@code
 * ContextLearner two = new ContextLearner(LearnerConfig.builder().perceptions(2).outputs(2)
 *         .errorMargins(0.1, 0.5).seed(7).build());
 * two.learn(new double[] {0.1, 0.2}, new double[] {3.0, -1.0});
 * double[] ys = two.predictAll(new double[] {0.1, 0.2});
 * }</pre>
 *
 * <p>Every public method validates its arguments before touching anything: a rejected call leaves
 * the learner exactly as it was. The same configuration (seed included) and the same calls give
 * bit-identical results. Exploitation reads but never changes what was learnt.
 *
 * <p>Not thread-safe, and it says so: a {@link #learn}, an exploitation, a {@link #snapshot},
 * {@link #statistics}, {@link #exportState} (so a save) or a listener change called while another
 * thread is inside one of them throws an {@link IllegalStateException} before touching anything
 * (one atomic flag set at entry and cleared at exit), so no call ever sees a cycle half done; the
 * calls must be confined to one thread at a time, or synchronised by the caller. Listeners are notified after the cycle has committed
 * (see {@link LearnerListener}); a {@link #learn} from a listener is refused.
 */
public final class ContextLearner {

    /**
     * The largest magnitude of a perception or an oracle value {@link #learn} accepts, 10<sup>100</sup>:
     * whatever the learner derives from the values seen (spans, radii, the sum of many half-widths,
     * the squares of a least-squares fit) then stays far below {@link Double#MAX_VALUE}, so every
     * range stays finite and a learner can always be saved (docs/SPECIFICATION.md §4).
     */
    public static final double MAX_MAGNITUDE = 1e100;

    private final LearnerAmas amas;
    private final LearnerConfig config;
    private final int n;
    private final int m;
    private final Scales scales;
    private final ContextIndex index;
    private final Counters counters = new Counters();
    private final Judge judge;
    private final List<LearnerListener> listeners = new ArrayList<>();
    /** The events of the current cycle, delivered to the listeners once it has committed. */
    private final List<Consumer<LearnerListener>> events = new ArrayList<>();
    /** The thread inside {@link #learn} or an exploitation, null when none is. */
    private final AtomicReference<Thread> user = new AtomicReference<>();
    private final UnproductiveSituation unproductive;
    private final CooperativeNeighborhood cooperation;
    private final Exploiter exploiter;
    private final PooledAnswer pooled;
    private final NearestContexts nearest;
    private final List<ContextAgent> valid = new ArrayList<>();
    private final List<ContextAgent> neighbors = new ArrayList<>();
    private final double[] lo;
    private final double[] hi;
    private final double[][] oneX = new double[1][];
    private final double[][] oneY = new double[1][];
    private final double[] oracle;
    private final double[] lastPrediction;
    /** The perceptions of the last exogenous situation learnt, empty before the first. */
    private double[] lastPerceptions = new double[0];
    /** Every model update of this learner, with no allocation per row. */
    private final AffineModelUpdate modelUpdate;
    /** The neighbourhood's cap in count, or null for the paper's radius only. */
    private final NeighborhoodCap neighborhoodCap;

    /**
     * A learner with no context yet.
     *
     * @param config the parameters
     * @throws IllegalArgumentException if {@code config} is null
     */
    public ContextLearner(LearnerConfig config) {
        this(Inputs.notNull(config, "config"), new SeededRandom(config.seed()));
    }

    private ContextLearner(LearnerConfig config, SeededRandom random) {
        this.amas = new LearnerAmas(this, random);
        this.config = config;
        this.n = config.perceptions();
        this.m = config.outputs();
        this.oracle = new double[m];
        this.lastPrediction = new double[m];
        this.judge = new Judge(config);
        this.scales = new Scales(config);
        this.index = new ContextIndex(n);
        this.unproductive = new UnproductiveSituation(this, n);
        this.cooperation = new CooperativeNeighborhood(this);
        this.exploiter = new Exploiter(this, n);
        this.pooled = new PooledAnswer(this, n, m, PooledAnswer.Settings.defaults(n));
        this.nearest = new NearestContexts(this, n);
        this.lo = new double[n];
        this.hi = new double[n];
        this.modelUpdate = new AffineModelUpdate(n, config.updateWeighting());
        if (config.artificialSpread() == ArtificialSpread.SPANS) {
            modelUpdate.spreadUnits(scales.span());
        }
        this.neighborhoodCap = config.neighborhoodCapped() ? new NeighborhoodCap(config.neighborhoodCap()) : null;
        index.rebuild(List.of(), scales.maxLength(), scales.span(), scales.min());
    }

    /** {@return the configuration} */
    public LearnerConfig config() {
        return config;
    }

    /** {@return the number of perceptions n} */
    public int perceptions() {
        return n;
    }

    /** {@return the number of outputs m} */
    public int outputs() {
        return m;
    }

    /**
     * Learns one exogenous learning situation {@code (P, O)} of m outputs: one learning cycle.
     *
     * @param perceptions the perception vector P, n finite values within {@link #MAX_MAGNITUDE} (not modified)
     * @param oracle the oracle values O, m finite values within {@link #MAX_MAGNITUDE} (not modified)
     * @throws IllegalArgumentException if P or O has the wrong length or a value that is not finite
     *     or beyond {@link #MAX_MAGNITUDE}; the learner is then unchanged
     * @throws IllegalStateException if called from a listener of this learner, or while another
     *     thread uses it; the learner is then unchanged
     * @throws RuntimeException what a listener threw, once the cycle is complete
     */
    public void learn(double[] perceptions, double[] oracle) {
        Inputs.perceptions(perceptions, n, "perceptions");
        Inputs.oracle(oracle, m);
        Inputs.learnable(perceptions, "perception");
        Inputs.learnable(oracle, "oracle");
        enter("learn");
        try {
            System.arraycopy(oracle, 0, this.oracle, 0, m);
            run(perceptions);
        } finally {
            user.set(null);
        }
    }

    /**
     * Learns one exogenous learning situation {@code (P, O)} of a learner of one output: one
     * learning cycle.
     *
     * @param perceptions the perception vector P, n finite values within {@link #MAX_MAGNITUDE} (not modified)
     * @param oracle the oracle value O, finite, within {@link #MAX_MAGNITUDE}
     * @throws IllegalArgumentException if P has the wrong length or a value that is not finite, or O
     *     is not finite, or a value is beyond {@link #MAX_MAGNITUDE}; the learner is then unchanged
     * @throws IllegalStateException if the learner has several outputs (use
     *     {@link #learn(double[], double[])}), or if called from a listener of this learner or while
     *     another thread uses it; the learner is then unchanged
     * @throws RuntimeException what a listener threw, once the cycle is complete
     */
    public void learn(double[] perceptions, double oracle) {
        requireOneOutput("learn(double[] perceptions, double oracle)", "learn(double[] perceptions, double[] oracle)");
        Inputs.perceptions(perceptions, n, "perceptions");
        Inputs.finite(oracle, "oracle");
        Inputs.learnable(perceptions, "perception");
        Inputs.learnable(oracle, "oracle");
        enter("learn");
        try {
            this.oracle[0] = oracle;
            run(perceptions);
        } finally {
            user.set(null);
        }
    }

    /**
     * Marks the calling thread as the one using the learner.
     *
     * @throws IllegalStateException if a thread already is: the same one (a listener calling back),
     *     or another one
     */
    private void enter(String call) {
        Thread me = Thread.currentThread();
        if (!user.compareAndSet(null, me)) {
            throw busy(call, me);
        }
    }

    private IllegalStateException busy(String call, Thread me) {
        if (user.get() == me) {
            return new IllegalStateException(call + " was called during a learning cycle of the same learner (from"
                    + " one of its listeners): a listener may read the learner (snapshot, statistics, predict)"
                    + " but not make it learn");
        }
        return new IllegalStateException(call + " was called while another thread is inside this learner: a"
                + " ContextLearner is not thread-safe; use one learner per thread or synchronise the calls");
    }

    private void run(double[] perceptions) {
        events.clear();
        double[] p = perceptions.clone();
        environment().present(p, oracle);
        amas.cycle();
        lastPerceptions = p;
        if (!listeners.isEmpty()) {
            notifyListeners();
        }
    }

    /**
     * Delivers the events of the cycle, which has committed, then its end: every listener hears every
     * event even if one throws; the first exception is rethrown at the end, the others suppressed in it.
     */
    private void notifyListeners() {
        RuntimeException failure = null;
        long cycle = cycles();
        events.add(l -> l.onCycleEnd(cycle));
        List<LearnerListener> audience = List.copyOf(listeners);
        for (Consumer<LearnerListener> event : events) {
            for (LearnerListener l : audience) {
                try {
                    event.accept(l);
                } catch (RuntimeException e) {
                    if (failure == null) {
                        failure = e;
                    } else if (failure != e) {
                        failure.addSuppressed(e);
                    }
                }
            }
        }
        events.clear();
        if (failure != null) {
            throw failure;
        }
    }


    private void requireOneOutput(String call, String instead) {
        if (m != 1) {
            throw new IllegalStateException(call + " is for a learner of one output; this learner has " + m
                    + " outputs: call " + instead);
        }
    }

    /**
     * Learns a batch of exogenous learning situations, one learning cycle per row, in order. Every row
     * is checked before the first is learnt: a malformed batch is refused whole and the learner is
     * then unchanged.
     *
     * @param perceptions one perception vector per situation, each n finite values within
     *     {@link #MAX_MAGNITUDE} (not modified)
     * @param oracles one oracle vector per situation, in the same order, each m finite values within
     *     {@link #MAX_MAGNITUDE} (not modified)
     * @throws IllegalArgumentException if an array is null, the counts differ, or a row is malformed
     *     (the message names the row); nothing is learnt then
     * @throws IllegalStateException if called from a listener of this learner, or while another
     *     thread uses it; nothing is learnt then
     * @throws RuntimeException what a listener threw, once that row's cycle is complete (the rows
     *     before it and that row are learnt, the later ones are not)
     */
    public void learn(double[][] perceptions, double[][] oracles) {
        if (perceptions == null) {
            throw new IllegalArgumentException("perceptions must not be null");
        }
        if (oracles == null) {
            throw new IllegalArgumentException("oracles must not be null");
        }
        if (perceptions.length != oracles.length) {
            throw new IllegalArgumentException("perceptions and oracles must hold as many rows, got "
                    + perceptions.length + " and " + oracles.length);
        }
        for (int r = 0; r < perceptions.length; r++) {
            try {
                Inputs.perceptions(perceptions[r], n, "perceptions");
                Inputs.oracle(oracles[r], m);
                Inputs.learnable(perceptions[r], "perception");
                Inputs.learnable(oracles[r], "oracle");
            } catch (IllegalArgumentException e) {
                throw new IllegalArgumentException("row " + r + ": " + e.getMessage(), e);
            }
        }
        enter("learn");
        try {
            for (int r = 0; r < perceptions.length; r++) {
                System.arraycopy(oracles[r], 0, this.oracle, 0, m);
                run(perceptions[r]);
            }
        } finally {
            user.set(null);
        }
    }

    /**
     * Predicts the output of a learner of one output for a full perception vector
     * (docs/SPECIFICATION.md §6), answered as {@link LearnerConfig#answer()} says.
     *
     * @param perceptions n finite values (not modified)
     * @return the prediction of the answering context (or contexts, pooled)
     * @throws IllegalArgumentException if the vector is malformed
     * @throws IllegalStateException if nothing was learnt yet, or the learner has several outputs
     *     (use {@link #predictAll(double[])})
     */
    public double predict(double[] perceptions) {
        requireOneOutput("predict(double[] perceptions)", "predictAll(double[] perceptions)");
        return exploitFull(perceptions).prediction();
    }

    /**
     * Predicts every output for a full perception vector (docs/SPECIFICATION.md §6), answered as
     * {@link LearnerConfig#answer()} says.
     *
     * @param perceptions n finite values (not modified)
     * @return the m predictions
     * @throws IllegalArgumentException if the vector is malformed
     * @throws IllegalStateException if nothing was learnt yet
     */
    public double[] predictAll(double[] perceptions) {
        return exploitFull(perceptions).predictions();
    }

    /**
     * Predicts every output for each of a batch of full perception vectors, answered as
     * {@link LearnerConfig#answer()} says. Every row is checked first.
     *
     * @param perceptions one vector of n finite values per query (not modified)
     * @return one row of m predictions per query, in order
     * @throws IllegalArgumentException if the array is null or a row is malformed (the message names
     *     the row)
     * @throws IllegalStateException if nothing was learnt yet
     */
    public double[][] predictAll(double[][] perceptions) {
        return predictAll(perceptions, config.answer());
    }

    /**
     * Predicts every output for each of a batch of full perception vectors, answered by {@code answer}.
     * Every row is checked first.
     *
     * @param perceptions one vector of n finite values per query (not modified)
     * @param answer how to answer
     * @return one row of m predictions per query, in order
     * @throws IllegalArgumentException if the array or the answer is null or a row is malformed (the
     *     message names the row)
     * @throws IllegalStateException if nothing was learnt yet
     */
    public double[][] predictAll(double[][] perceptions, AnswerMode answer) {
        List<Exploitation> all = exploitAll(perceptions, answer);
        double[][] out = new double[all.size()][];
        for (int r = 0; r < out.length; r++) {
            out[r] = all.get(r).predictions();
        }
        return out;
    }

    /**
     * Exploits the learnt contexts for each of a batch of full perception vectors. Every row is
     * checked first.
     *
     * @param perceptions one vector of n finite values per query (not modified)
     * @param answer how to answer
     * @return one answer per query, in order: predictions, the contexts that answered, their
     *     confidence and whether the query was inside a context and the learnt ranges
     * @throws IllegalArgumentException if the array or the answer is null or a row is malformed (the
     *     message names the row)
     * @throws IllegalStateException if nothing was learnt yet
     */
    public List<Exploitation> exploitAll(double[][] perceptions, AnswerMode answer) {
        if (perceptions == null) {
            throw new IllegalArgumentException("perceptions must not be null");
        }
        requireAnswer(answer);
        double[][] rows = new double[perceptions.length][];
        for (int r = 0; r < rows.length; r++) {
            try {
                Inputs.perceptions(perceptions[r], n, "perceptions");
            } catch (IllegalArgumentException e) {
                throw new IllegalArgumentException("row " + r + ": " + e.getMessage(), e);
            }
            rows[r] = perceptions[r].clone();
        }
        requireContexts("predict");
        return guarded(() -> {
            List<Exploitation> out = new ArrayList<>(rows.length);
            for (double[] p : rows) {
                out.add(full(p, answer));
            }
            return out;
        });
    }

    /**
     * Exploits the learnt contexts with every perception given, answered as
     * {@link LearnerConfig#answer()} says.
     *
     * @param perceptions n finite values (not modified)
     * @return the m predictions, the (unchanged) perceptions, the answering context and how far the
     *     answer can be trusted
     * @throws IllegalArgumentException if the vector is malformed
     * @throws IllegalStateException if nothing was learnt yet
     */
    public Exploitation exploitFull(double[] perceptions) {
        return exploitFull(perceptions, config.answer());
    }

    /**
     * Exploits the learnt contexts with every perception given, answered by {@code answer}
     * (docs/SPECIFICATION.md §6): the paper's best context, or the nearest contexts pooled.
     *
     * @param perceptions n finite values (not modified)
     * @param answer how to answer
     * @return the m predictions, the (unchanged) perceptions, the answering contexts and how far the
     *     answer can be trusted
     * @throws IllegalArgumentException if the vector is malformed or the answer null
     * @throws IllegalStateException if nothing was learnt yet
     */
    public Exploitation exploitFull(double[] perceptions, AnswerMode answer) {
        Inputs.perceptions(perceptions, n, "perceptions");
        requireAnswer(answer);
        requireContexts("predict");
        double[] p = perceptions.clone();
        return guarded(() -> full(p, answer));
    }

    private Exploitation full(double[] p, AnswerMode answer) {
        if (answer == AnswerMode.POOLED) {
            return pooled.answer(p, exploiter.insideSomeContext(p));
        }
        int[] all = new int[n];
        for (int i = 0; i < n; i++) {
            all[i] = i;
        }
        return exploiter.exploit(all, p);
    }

    private static void requireAnswer(AnswerMode answer) {
        if (answer == null) {
            throw new IllegalArgumentException("answer must be one of " + Arrays.toString(AnswerMode.values())
                    + ", got null");
        }
    }

    /**
     * The contexts nearest to a point, read-only (docs/SPECIFICATION.md §6, "The contexts around a
     * point"): in the order of "the closest" (§4), by the distance to their boxes in units of the
     * perception spans (0 inside), then by the distance to their centres, then by age. They are
     * what {@link AnswerMode#POOLED} pools. Nothing of the learner changes.
     *
     * @param point n finite values (not modified)
     * @param k how many, &ge; 1
     * @return the {@code min(k, contexts)} nearest contexts, nearest first, each with its box,
     *     confidence and models and its distances to the point
     * @throws IllegalArgumentException if the point is malformed or {@code k < 1}
     * @throws IllegalStateException if nothing was learnt yet
     */
    public List<Neighbor> neighborhood(double[] point, int k) {
        Inputs.perceptions(point, n, "point");
        if (k < 1) {
            throw new IllegalArgumentException("k must be >= 1, got " + k);
        }
        requireContexts("neighborhood");
        double[] p = point.clone();
        return guarded(() -> {
            int found = nearest.find(p, k);
            List<Neighbor> out = new ArrayList<>(found);
            for (int r = 0; r < found; r++) {
                out.add(new Neighbor(nearest.context(r).snapshot(), Math.sqrt(nearest.boxDistance2(r)),
                        Math.sqrt(nearest.centreDistance2(r))));
            }
            nearest.clear();
            return List.copyOf(out);
        });
    }

    /**
     * Exploits the learnt contexts with only some perceptions given (sub-perceptions, docs/SPECIFICATION.md
     * §6): the others are completed with the centres of the answering context's ranges.
     *
     * @param givenIndices the perceptions given, each in [0, n), none repeated (not modified)
     * @param givenValues their finite values, in the same order (not modified)
     * @return the completed perceptions, the m predictions and the answering context
     * @throws IllegalArgumentException if an index is out of range or repeated, the lengths differ or
     *     a value is not finite
     * @throws IllegalStateException if nothing was learnt yet
     */
    public Exploitation exploit(int[] givenIndices, double[] givenValues) {
        Inputs.subPerceptions(givenIndices, givenValues, n);
        requireContexts("exploit");
        return exploitGuarded(givenIndices.clone(), givenValues.clone());
    }

    /**
     * Exploits the learnt contexts with only some perceptions given, as the authors' original
     * implementation does (docs/SPECIFICATION.md §6, "the original implementation's rule"): the
     * perceptions not given
     * keep the stale values of the last exogenous situation learnt ({@link #lastPerceptions()}),
     * which then count in the choice of the answering context. The valid contexts are those whose
     * ranges on the given perceptions hold the given values, as in {@link #exploit}; the one whose
     * centre is nearest to the full vector (given values, stale values elsewhere) over every
     * perception answers (each coordinate divided by its span, as every distance of the learner;
     * ties: older). With none valid, it answers as {@link #exploit} does, on the given perceptions
     * only (the original measures its nearest context outside the valid ones on the
     * sub-perceptions). The perceptions not given are then completed with the centres of the
     * answering context's ranges, as in {@link #exploit}. It never changes the learner.
     *
     * @param givenIndices the perceptions given, each in [0, n), none repeated (not modified)
     * @param givenValues their finite values, in the same order (not modified)
     * @return the completed perceptions, the m predictions and the answering context
     * @throws IllegalArgumentException if an index is out of range or repeated, the lengths differ or
     *     a value is not finite
     * @throws IllegalStateException if nothing was learnt yet, or the learner does not hold its last
     *     situation (restored from a state without it)
     */
    public Exploitation exploitAsOriginal(int[] givenIndices, double[] givenValues) {
        Inputs.subPerceptions(givenIndices, givenValues, n);
        requireContexts("exploitAsOriginal");
        if (lastPerceptions.length != n) {
            throw new IllegalStateException("exploitAsOriginal needs the last learnt situation's perceptions; this"
                    + " learner was restored from a state that does not hold them: learn one situation first");
        }
        int[] indices = givenIndices.clone();
        double[] values = givenValues.clone();
        return guarded(() -> exploiter.exploitAsOriginal(indices, values, lastPerceptions));
    }

    /**
     * {@return a copy of the perceptions of the last exogenous situation learnt (what the original
     * implementation's perception vector still holds when it exploits), or an empty array if the learner
     * holds none (nothing learnt yet)}
     *
     * @throws IllegalStateException if another thread is inside this learner
     */
    public double[] lastPerceptions() {
        return guarded(() -> lastPerceptions.clone());
    }

    /**
     * Runs a read of the contexts as the learner's user; from a listener (the thread already inside
     * {@link #learn}, whose cycle has committed) it runs as part of that call.
     */
    private <T> T guarded(Supplier<T> read) {
        Thread me = Thread.currentThread();
        if (user.compareAndSet(null, me)) {
            try {
                return read.get();
            } finally {
                user.set(null);
            }
        }
        if (user.get() != me) {
            throw busy("a read of the learner (an exploitation, snapshot, statistics, exportState or a listener"
                    + " change)", me);
        }
        return read.get();
    }

    /**
     * Runs an exploitation as the learner's user; from a listener (the thread already inside
     * {@link #learn}, whose cycle has committed) it runs as part of that call.
     */
    private Exploitation exploitGuarded(int[] indices, double[] values) {
        return guarded(() -> exploiter.exploit(indices, values));
    }

    private void requireContexts(String what) {
        if (agentCount() == 0) {
            throw new IllegalStateException(what + " needs at least one learnt situation; the learner has no context yet");
        }
    }

    /**
     * {@return an immutable view of every context, in creation order, and the counters}
     *
     * @throws IllegalStateException if another thread is inside this learner (never a torn view)
     */
    public LearnerSnapshot snapshot() {
        return guarded(() -> {
            List<ContextSnapshot> list = new ArrayList<>(agentCount());
            for (ContextAgent c : contexts()) {
                list.add(c.snapshot());
            }
            return new LearnerSnapshot(list, counters());
        });
    }

    /**
     * {@return the counters of the rules so far}
     *
     * @throws IllegalStateException if another thread is inside this learner
     */
    public LearnerStatistics statistics() {
        return guarded(this::counters);
    }

    private LearnerStatistics counters() {
        return counters.toStatistics(cycles(), agentCount());
    }

    /**
     * Adds a listener; it is called synchronously at the end of each learning cycle, once the
     * cycle has committed ({@link LearnerListener}).
     *
     * @param listener the listener
     * @throws IllegalArgumentException if {@code listener} is null
     * @throws IllegalStateException if another thread is inside this learner
     */
    public void addListener(LearnerListener listener) {
        Inputs.notNull(listener, "listener");
        guarded(() -> listeners.add(listener));
    }

    /**
     * {@return whether it was removed}
     *
     * @param listener a listener added before
     * @throws IllegalStateException if another thread is inside this learner
     */
    public boolean removeListener(LearnerListener listener) {
        return guarded(() -> listeners.remove(listener));
    }

    /**
     * {@return the complete state, from which {@link #fromState(LearnerState)} continues exactly}
     *
     * @throws IllegalStateException if another thread is inside this learner (never a torn state)
     */
    public LearnerState exportState() {
        return guarded(() -> {
            List<ContextState> states = new ArrayList<>(agentCount());
            for (ContextAgent c : contexts()) {
                states.add(c.state());
            }
            return new LearnerState(config, amas.nextContextId(), environment().seededRandom().state(),
                    scales.min(), scales.max(), scales.oracleMin(), scales.oracleMax(), scales.reference(),
                    counters(), states, lastPerceptions);
        });
    }

    /**
     * A learner that continues exactly from a state given by {@link #exportState()}.
     *
     * @param state the state
     * @return the restored learner
     * @throws IllegalArgumentException if the state is null or inconsistent
     */
    public static ContextLearner fromState(LearnerState state) {
        Inputs.notNull(state, "state");
        ContextLearner learner = new ContextLearner(state.config(), SeededRandom.fromState(state.randomState()));
        LearnerStatistics s = state.statistics();
        learner.scales.restore(state.perceptionMin(), state.perceptionMax(), state.outputMin(), state.outputMax(),
                state.referenceSpans(), s.learningCycles() > 0);
        learner.index.rebuild(List.of(), learner.scales.maxLength(), learner.scales.span(), learner.scales.min());
        learner.amas.restore(state.nextContextId(), s.learningCycles());
        learner.counters.restore(s);
        for (ContextState c : state.contexts()) {
            learner.amas.addAgent(new ContextAgent(learner, c));
        }
        learner.amas.commitAdditions();
        learner.lastPerceptions = state.lastPerceptions();
        learner.index.rebuild(learner.contexts(), learner.scales.maxLength(), learner.scales.span(),
                learner.scales.min());
        return learner;
    }

    // ---- the learning cycle, run by the AMAS ----------------------------------------------------

    /** Step 1: perceives, updates the scales (full uselessness pass), finds the neighbourhood. */
    void onSystemCycleBegin() {
        double[] p = environment().perceptions();
        boolean first = !scales.seen();
        boolean pass = scales.observe(p, environment().oracle());
        if (pass) {
            double[] aed = scales.aed();
            for (ContextAgent c : contexts()) {
                if (c.isUseless(aed)) {
                    destroyUseless(c);
                }
            }
        }
        if (first || pass || index.outgrown(agentCount())) {
            index.rebuild(contexts(), scales.maxLength(), scales.span(), scales.min());
        }
        neighbors.clear();
        valid.clear();
        double[] radius = scales.neighborhoodRadius();
        for (int i = 0; i < n; i++) {
            lo[i] = p[i] - radius[i];
            hi[i] = p[i] + radius[i];
        }
        index.query(lo, hi, neighbors);
        if (neighborhoodCap != null) {
            neighborhoodCap.apply(neighbors, p, scales.span());
        }
        for (ContextAgent c : neighbors) {
            if (c.box().contains(p)) {
                valid.add(c);
            }
        }
    }

    /** @return the contexts the cycle activates: the neighbourhood, in id order */
    List<ContextAgent> agentsToActivate() {
        return neighbors;
    }

    /** Steps 4-6: the best context, the unproductive situation and cooperation. */
    void onSystemCycleEnd() {
        double[] p = environment().perceptions();
        double[] oracle = environment().oracle();
        ContextAgent best = null;
        for (ContextAgent c : valid) {
            if (c.judgement() == Judgement.GOOD && !c.isDestroyed() && (best == null
                    || c.confidence() > best.confidence()
                    || (c.confidence() == best.confidence() && c.error() < best.error()))) {
                best = c;
            }
        }
        if (best == null) {
            best = contradicted();
        }
        if (best == null) {
            best = unproductive.extend(p, oracle);
        }
        if (best == null) {
            best = unproductive.create(p, oracle, neighbors);
        }
        boolean bestIsNeighbor = Collections.binarySearch(neighbors, best,
                (a, b) -> Long.compare(a.id(), b.id())) >= 0;
        counters.neighborhoodSizeSum += neighbors.size() - (bestIsNeighbor ? 1 : 0);
        if (config.cooperative()) {
            best.model().predictAll(p, lastPrediction);
            cooperation.cooperate(best, neighbors, p, lastPrediction);
        }
    }

    /**
     * The context that absorbed a contradictory situation at its creation point this cycle, the most
     * confident then the least wrong (ties: lowest id), or null: it stands for the situation instead
     * of a duplicate context created at the same place.
     */
    private ContextAgent contradicted() {
        ContextAgent chosen = null;
        for (ContextAgent c : valid) {
            if (c.absorbedContradiction() && !c.isDestroyed() && (chosen == null
                    || c.confidence() > chosen.confidence()
                    || (c.confidence() == chosen.confidence() && c.error() < chosen.error()))) {
                chosen = c;
            }
        }
        return chosen;
    }

    // ---- services for the agents and the rules ---------------------------------------------------

    /** @return the AMAS the contexts belong to */
    LearnerAmas amas() {
        return amas;
    }

    Collection<ContextAgent> contexts() {
        return amas.contexts();
    }

    /** @return the current situation and the generator, for the rules of this package */
    LearningEnvironment environment() {
        return amas.environment();
    }

    private long cycles() {
        return amas.cycles();
    }

    private int agentCount() {
        return amas.agentCount();
    }

    /** Adds a context created in this cycle; it joins the population at the end of the cycle. */
    void addContext(ContextAgent c) {
        amas.addAgent(c);
    }

    Scales scales() {
        return scales;
    }

    ContextIndex index() {
        return index;
    }

    Judge judge() {
        return judge;
    }

    /** Updates a context's model with the current exogenous situation at the learning weight. */
    void learnExogenous(ContextAgent c) {
        oneX[0] = environment().perceptions();
        oneY[0] = environment().oracle();
        ValidityBox box = c.box();
        counters.failedFits += modelUpdate.update(c.model(), oneX, oneY, 1, config.learningWeight(),
                box.startsView(), box.endsView(), environment().random());
        c.absorbed();
    }

    void learnEndogenous(ContextAgent best, double[][] xs, double[][] ys, int count) {
        ValidityBox box = best.box();
        counters.failedFits += modelUpdate.update(best.model(), xs, ys, count, config.endogenousWeight(),
                box.startsView(), box.endsView(), environment().random());
    }

    void judged(ContextAgent c, boolean good, double error) {
        if (good) {
            counters.good++;
        } else {
            counters.bad++;
        }
        if (!listeners.isEmpty()) {
            long id = c.id();
            events.add(l -> l.onJudged(id, good, error));
        }
    }

    void shrunk(ContextAgent c, int perception) {
        index.moved(c);
        if (!listeners.isEmpty()) {
            long id = c.id();
            events.add(l -> l.onContextShrunk(id, perception));
        }
    }

    void destroyUseless(ContextAgent c) {
        if (!c.isDestroyed()) {
            c.markDestroyed();
            counters.destroyed++;
            if (!listeners.isEmpty()) {
                long id = c.id();
                events.add(l -> l.onContextDestroyed(id));
            }
        }
    }

    void extended(ContextAgent c) {
        counters.extensions++;
        if (!listeners.isEmpty()) {
            long id = c.id();
            events.add(l -> l.onContextExtended(id));
        }
    }

    void created(ContextAgent c) {
        counters.created++;
        if (!listeners.isEmpty()) {
            ContextSnapshot s = c.snapshot();
            events.add(l -> l.onContextCreated(s));
        }
    }

    void cooperated(ContextAgent best, int proposed, int kept) {
        counters.endogenousProposed += proposed;
        counters.endogenousKept += kept;
        if (!listeners.isEmpty()) {
            long id = best.id();
            events.add(l -> l.onEndogenousSituations(id, proposed, kept));
        }
    }
}
