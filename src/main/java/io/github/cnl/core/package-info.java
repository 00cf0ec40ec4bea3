/**
 * The learner: context agents with validity ranges, confidence and local affine models, which
 * cooperate with their neighbours through endogenous learning situations.
 */
package io.github.cnl.core;
