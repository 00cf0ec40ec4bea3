package io.github.cnl.core;

import io.github.cnl.amas.Agent;
import io.github.cnl.core.model.LocalModel;

/**
 * A context agent {@code C = {R, f, c}}: validity ranges, a local model of one affine function per
 * output and an integer confidence (docs/SPECIFICATION.md §2). In a learning cycle it is activated only if it is valid for the
 * situation or in its neighbourhood; then it is judged if valid ({@link #onDecide()}, which first
 * notes its half-widths for a creation), applies its judgement and destroys itself if it became
 * useless ({@link #onAct()}); judged bad at its own creation point, where no border can separate
 * the contradictory situations, it learns the situation instead of moving a border
 * (docs/SPECIFICATION.md §5, step 2). The learner's system-level rules (best context, extension, creation,
 * cooperation) use the package-private methods.
 */
final class ContextAgent extends Agent<LearnerAmas, LearningEnvironment> {

    private final ValidityBox box;
    private final LocalModel model;
    private int confidence;
    private int absorbed;
    private final double[] notedHalfWidths;
    private Judgement judgement = Judgement.NONE;
    private long judgedInCycle = -1;
    private long absorbedInCycle = -1;
    private double error;
    private final int[][] indexCells = new int[ContextIndex.slots()][];
    private int visitStamp;

    ContextAgent(ContextLearner learner, ValidityBox box, LocalModel model) {
        super(learner.amas());
        this.box = box;
        this.model = model;
        this.notedHalfWidths = new double[box.dimension()];
    }

    ContextAgent(ContextLearner learner, ContextState state) {
        super(learner.amas(), state.id());
        this.box = new ValidityBox(state.start(), state.end());
        this.model = LocalModel.of(state.models());
        this.confidence = state.confidence();
        this.absorbed = state.absorbed();
        this.notedHalfWidths = new double[box.dimension()];
    }

    @Override
    protected void onPerceive() {
        judgement = Judgement.NONE;
    }

    @Override
    protected void onDecide() {
        double[] p = environment().perceptions();
        if (box.contains(p)) {
            for (int i = 0; i < notedHalfWidths.length; i++) {
                notedHalfWidths[i] = box.halfWidth(i);
            }
            double[] oracle = environment().oracle();
            Judge judge = amas().learner().judge();
            error = judge.error(model, p, oracle);
            judgement = judge.isGood(model, p, oracle, error) ? Judgement.GOOD : Judgement.BAD;
            judgedInCycle = amas().cycles();
        }
    }

    @Override
    protected void onAct() {
        ContextLearner learner = amas().learner();
        if (judgement != Judgement.NONE) {
            double[] p = environment().perceptions();
            boolean updated = false;
            if (isYoung()) {
                learner.learnExogenous(this);
                updated = true;
            }
            if (judgement == Judgement.GOOD) {
                confidence++;
                if (!updated) {
                    learner.learnExogenous(this);
                }
                learner.judged(this, true, error);
            } else {
                confidence--;
                learner.judged(this, false, error);
                if (isAtCreationPoint(p)) {
                    if (!updated) {
                        learner.learnExogenous(this);
                    }
                    absorbedInCycle = amas().cycles();
                } else {
                    int moved = BorderMove.exclude(box, p);
                    if (moved < 0) {
                        learner.destroyUseless(this);
                        return;
                    }
                    learner.shrunk(this, moved);
                }
            }
        }
        if (isUseless(amas().learner().scales().aed())) {
            learner.destroyUseless(this);
        }
    }

    /**
     * Whether {@code p} is, on every perception, at the centre of this box up to the rounding of
     * computing it: where a context created at {@code p} and never moved since stands. A context
     * judged bad there cannot be shrunk away from its own creation point, where it learnt its first
     * situation: the two contradictory situations share their perceptions, so no border separates
     * them (docs/SPECIFICATION.md §5, step 2). Data that never repeat a perception vector exactly
     * never meet a centre after the creation cycle.
     */
    private boolean isAtCreationPoint(double[] p) {
        for (int i = 0; i < p.length; i++) {
            double s = box.start(i);
            double e = box.end(i);
            if (Math.abs(p[i] - box.centre(i)) > 2 * Math.ulp(Math.max(Math.abs(s), Math.abs(e)))) {
                return false;
            }
        }
        return true;
    }

    /** @return whether this context absorbed the situation of the current cycle at its creation point */
    boolean absorbedContradiction() {
        return absorbedInCycle == amas().cycles();
    }

    boolean isUseless(double[] aed) {
        for (int i = 0; i < aed.length; i++) {
            if (box.length(i) < aed[i]) {
                return true;
            }
        }
        return false;
    }

    boolean isYoung() {
        return absorbed < amas().learner().config().youngSituations();
    }

    void absorbed() {
        absorbed++;
    }

    void incrementConfidence() {
        confidence++;
    }

    void markDestroyed() {
        destroy();
    }

    ValidityBox box() {
        return box;
    }

    LocalModel model() {
        return model;
    }

    /** @return the judgement of the current cycle ({@link Judgement#NONE} if not judged in it) */
    Judgement judgement() {
        return judgedInCycle == amas().cycles() ? judgement : Judgement.NONE;
    }

    /** @return the error of the judgement of the current cycle, as {@link ContextLearner} measures it for tie-breaks */
    double error() {
        return error;
    }

    /**
     * The half-width of range {@code i} as it was at step 1 of the current cycle. Only a valid
     * context's box moves before a creation (its bad judgement), so only valid contexts note their
     * half-widths (when judged); the box of any other context is still as it was at step 1.
     */
    double halfWidthAtPerception(int i) {
        return judgedInCycle == amas().cycles() ? notedHalfWidths[i] : box.halfWidth(i);
    }

    int[] indexCells(int slot) {
        return indexCells[slot];
    }

    void setIndexCells(int slot, int[] cells) {
        indexCells[slot] = cells;
    }

    int visitStamp() {
        return visitStamp;
    }

    void setVisitStamp(int stamp) {
        this.visitStamp = stamp;
    }

    /** @return the confidence */
    public int confidence() {
        return confidence;
    }

    /** @return an immutable view of this context */
    public ContextSnapshot snapshot() {
        return new ContextSnapshot(id(), box.starts(), box.ends(), confidence, coefficients());
    }

    ContextState state() {
        return new ContextState(id(), box.starts(), box.ends(), confidence, coefficients(), absorbed);
    }

    private double[][] coefficients() {
        double[][] a = new double[model.outputs()][];
        for (int k = 0; k < a.length; k++) {
            a[k] = model.coefficients(k);
        }
        return a;
    }
}
