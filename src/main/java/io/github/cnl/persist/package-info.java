/**
 * Saving and loading learners: {@link io.github.cnl.persist.LearnerFile} writes and reads the complete
 * state of a {@link io.github.cnl.core.ContextLearner} ({@link io.github.cnl.core.LearnerState}), so
 * that a loaded learner continues exactly as the saved one would have; {@link
 * io.github.cnl.persist.ArmModelFile} adds the arm a learner of inverse kinematics was trained on.
 * Uses jackson-core's streaming API, an optional dependency of cnl: a library user who saves or loads
 * adds {@code com.fasterxml.jackson.core:jackson-core}; without it the entry points throw an
 * {@link java.lang.IllegalStateException} that says so.
 *
 * <h2>The learner file, format {@code cnl-learner}, version 1</h2>
 *
 * <p>UTF-8, pretty-printed JSON, one object (the comments below explain, they are not in the file);
 * the fields are written in this order and all are
 * required (a reader of version 1 refuses a missing, mistyped or unknown field):
 *
 * <pre>{@code
 * {
 *   "format" : "cnl-learner",            // identifies the file
 *   "version" : 1,                       // bumped on any incompatible change
 *   "config" : {                         // every LearnerConfig component, by name
 *     "perceptions" : 3, "errorMargin" : 1.0, "precisionRange" : 0.03,
 *     "neighborhoodMultiplier" : 8.0, "endogenousWeight" : 0.1, "learningWeight" : 0.1,
 *     "youngSituations" : 6, "predictionError" : "ABSOLUTE", "seed" : "42" },
 *   "nextContextId" : 57,                // the id of the next context created
 *   "random" : [ "-3916...", "...", "...", "..." ],   // the 4 state words of SeededRandom
 *   "scales" : {                         // what the learner has seen (ALGORITHM.md §3)
 *     "perceptionMin" : [ ... ], "perceptionMax" : [ ... ],     // n values each
 *     "oracleMin" : -1.2, "oracleMax" : 3.4,
 *     "referenceSpans" : [ ... ] },      // n spans of the last full uselessness pass
 *   "statistics" : {                     // every LearnerStatistics counter, by name
 *     "learningCycles" : 1000, "contextsAlive" : 2, "contextsCreated" : 60,
 *     "contextsDestroyed" : 58, "extensions" : 12, "goodPredictions" : 900,
 *     "badPredictions" : 80, "endogenousProposed" : 0, "endogenousKept" : 0,
 *     "neighborhoodSizeSum" : 0, "failedFits" : 0 },
 *   "contexts" : [                       // the living contexts, in creation (id) order
 *     { "id" : 3, "confidence" : 14, "absorbed" : 20,
 *       "start" : [ ... ], "end" : [ ... ],           // n validity ranges
 *       "coefficients" : [ ... ] }, ... ]             // a_0, a_1 .. a_n of the local model
 * }
 * }</pre>
 *
 * <p>Numbers: a {@code double} is written as the shortest decimal that parses back to the same bits,
 * so every value round-trips exactly; the non-finite values (possible only in the scales of a learner
 * that has seen no situation) are the strings {@code "NaN"}, {@code "Infinity"} and
 * {@code "-Infinity"}. The 64-bit {@code seed} and {@code random} words are decimal strings, so that
 * tools reading JSON numbers as doubles (JavaScript, older jq) cannot round them; readers also accept
 * them as JSON integers. Counters and ids are JSON integers.
 *
 * <p>Refusals: reading throws an {@link io.github.cnl.persist.InvalidLearnerFileException} whose
 * message names the file and the problem and whose {@code reason()} is one of: not JSON (empty,
 * truncated or malformed, with line and column), not a cnl file ({@code "format"} missing or another),
 * unsupported version, corrupted (the field's path, e.g. {@code contexts[3].start[1]}, and what is
 * wrong, including every check of the core's records), or another number of perceptions than the
 * caller expects. Writing goes to a temporary file in the target's directory, forced to the device,
 * then renamed over the target, so a failed or interrupted save never destroys the previous one.
 *
 * <h2>The arm sidecar, format {@code cnl-arm}, version 1</h2>
 *
 * <p>Next to a model {@code M}, the file {@code M.arm.json} describes the arm of equal segments the
 * learner was trained on: {@code {"format": "cnl-arm", "version": 1, "joints": 3, "armLength": 50.0,
 * "angleUnit": "CENTIRADIAN"}}.
 */
package io.github.cnl.persist;
