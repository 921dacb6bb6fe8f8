"""The model file: schema, loading and validation, atmosphere."""

from dpflutter.model.load import load_model, model_from_data
from dpflutter.model.schema import Model, Propeller, Wing

__all__ = ["Model", "Propeller", "Wing", "load_model", "model_from_data"]
